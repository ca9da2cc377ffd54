"""The NumPy twin of the solver's models: drag, wall hydrodynamics, Brownian motion,
DLVO surface forces, their equilibria, and deposition theory.

SI units throughout; every force/energy function is vectorised over the
separation h (surface to surface, metres) and returns ``np.float64`` for
scalar input, an array otherwise. Scalar forces are positive for repulsion,
so Van der Waals forces are negative. Equation numbers "(4.x)" are the
source thesis's.

Model names are the words the solver's ``particleProperties`` uses:
Van der Waals ``none | Gregory | SchenkelKitchener | Czarnecki``,
double layer ``none | constantCharge | constantPotential | LSA`` and
hydrophobic ``none | exponential | powerLaw | doubleExponential``.

Modules (every public name is re-exported here, so ``physics.X`` works):

- ``constants``: physical constants and the verification cases' default properties;
- ``drag``: Schiller-Naumann drag, weight and the drag-implicit velocity update;
- ``wall_hydrodynamics``: Brenner's and Goldman-Cox-Brenner's wall corrections;
- ``brownian``: near-wall diffusivities, their drift, the barometric distribution;
- ``dlvo``: Van der Waals, double-layer and hydrophobic forces, sphere-wall and sphere-sphere;
- ``equilibrium``: energy barrier, secondary minimum, resting separations;
- ``deposition``: the Leveque flux and the continuum deposition theory.
"""

from __future__ import annotations

from pycolloid.physics._validation import (
    FloatArray,
    Floats,
)
from pycolloid.physics.brownian import (
    barometric_cdf,
    barometric_distribution,
    sedimentation_length,
    stokes_einstein,
    wall_diffusivities,
    wall_diffusivity_drift,
)
from pycolloid.physics.constants import (
    CONCENTRATION_DEFAULT,
    E_CHARGE,
    EPS0,
    EPS_R_DEFAULT,
    G_DEFAULT,
    HAMAKER_DEFAULT,
    K_B,
    N_A,
    NU_DEFAULT,
    RADIUS_DEFAULT,
    RHO_DEFAULT,
    RHO_P_DEFAULT,
    T_DEFAULT,
    VALENCE_DEFAULT,
    WAVELENGTH_DEFAULT,
    ZETA_TABLE,
)
from pycolloid.physics.deposition import (
    LEVEQUE_CONSTANT,
    leveque_flux,
    leveque_peclet,
    leveque_thickness,
    poiseuille_profile,
    poiseuille_wall_shear_rate,
)
from pycolloid.physics.dlvo import (
    EDL_MODELS,
    GREGORY_B,
    HYDROPHOBIC_MODELS,
    SK_SPHERE_C,
    SK_WALL_C,
    VDW_MODELS,
    VDW_SPHERE_SPHERE_MODELS,
    SurfaceKeywords,
    SurfaceProperties,
    VdwKernel,
    colloidal_energy,
    colloidal_force,
    debye_kappa,
    debye_length,
    edl_energy,
    edl_energy_sphere_sphere,
    edl_force,
    edl_force_sphere_sphere,
    hydrophobic_energy,
    hydrophobic_force,
    reduced_potential,
    reduced_radius,
    surface_properties,
    vdw_energy,
    vdw_energy_sphere_sphere,
    vdw_force,
    vdw_force_sphere_sphere,
    zeta_potentials,
)
from pycolloid.physics.drag import (
    drag_coefficient,
    implicit_velocity_update,
    net_gravity,
    particle_relaxation_time,
    particle_weight,
    reynolds,
    schiller_naumann,
    stokes_terminal_velocity,
)
from pycolloid.physics.equilibrium import (
    energy_barrier,
    pair_resting_separation,
    resting_separation,
    secondary_minimum,
)
from pycolloid.physics.wall_hydrodynamics import (
    GCB_PARALLEL_TABLE,
    GCB_SHEAR_TABLE,
    brenner_series,
    faxen_parallel,
    gcb_parallel_lubrication,
    wall_drag_normal,
    wall_drag_normal_derivative,
    wall_drag_parallel,
    wall_shear_force_factor,
)

__all__ = [
    "CONCENTRATION_DEFAULT",
    "EDL_MODELS",
    "EPS0",
    "EPS_R_DEFAULT",
    "E_CHARGE",
    "FloatArray",
    "Floats",
    "GCB_PARALLEL_TABLE",
    "GCB_SHEAR_TABLE",
    "GREGORY_B",
    "G_DEFAULT",
    "HAMAKER_DEFAULT",
    "HYDROPHOBIC_MODELS",
    "K_B",
    "LEVEQUE_CONSTANT",
    "NU_DEFAULT",
    "N_A",
    "RADIUS_DEFAULT",
    "RHO_DEFAULT",
    "RHO_P_DEFAULT",
    "SK_SPHERE_C",
    "SK_WALL_C",
    "SurfaceKeywords",
    "SurfaceProperties",
    "T_DEFAULT",
    "VALENCE_DEFAULT",
    "VDW_MODELS",
    "VDW_SPHERE_SPHERE_MODELS",
    "VdwKernel",
    "WAVELENGTH_DEFAULT",
    "ZETA_TABLE",
    "barometric_cdf",
    "barometric_distribution",
    "brenner_series",
    "colloidal_energy",
    "colloidal_force",
    "debye_kappa",
    "debye_length",
    "drag_coefficient",
    "edl_energy",
    "edl_energy_sphere_sphere",
    "edl_force",
    "edl_force_sphere_sphere",
    "energy_barrier",
    "faxen_parallel",
    "gcb_parallel_lubrication",
    "hydrophobic_energy",
    "hydrophobic_force",
    "implicit_velocity_update",
    "leveque_flux",
    "leveque_peclet",
    "leveque_thickness",
    "net_gravity",
    "pair_resting_separation",
    "particle_relaxation_time",
    "particle_weight",
    "poiseuille_profile",
    "poiseuille_wall_shear_rate",
    "reduced_potential",
    "reduced_radius",
    "resting_separation",
    "reynolds",
    "schiller_naumann",
    "secondary_minimum",
    "sedimentation_length",
    "stokes_einstein",
    "stokes_terminal_velocity",
    "surface_properties",
    "vdw_energy",
    "vdw_energy_sphere_sphere",
    "vdw_force",
    "vdw_force_sphere_sphere",
    "wall_diffusivities",
    "wall_diffusivity_drift",
    "wall_drag_normal",
    "wall_drag_normal_derivative",
    "wall_drag_parallel",
    "wall_shear_force_factor",
    "zeta_potentials",
]
