"""Physical constants and the default properties of the verification cases (SI units)."""

from __future__ import annotations

from pycolloid import models

# --- constants (CODATA 2018, physics.md, Conventions and constants) ---------------------------------

K_B: float = 1.380649e-23  #: Boltzmann constant [J/K] (exact)
E_CHARGE: float = 1.602176634e-19  #: elementary charge [C] (exact)
N_A: float = 6.02214076e23  #: Avogadro constant [1/mol] (exact)
EPS0: float = 8.8541878128e-12  #: vacuum permittivity [F/m]

# --- the solver's defaults (pycolloid.models) ----------------------------------------------------

T_DEFAULT: float = float(models.default("colloidal", "T"))  #: temperature [K]
EPS_R_DEFAULT: float = float(models.default("colloidal", "eps_r"))  #: relative permittivity of water
WAVELENGTH_DEFAULT: float = float(models.default("colloidal", "wavelength"))  #: retardation wavelength [m]
VALENCE_DEFAULT: float = float(models.default("colloidal", "valence"))  #: counter-ion valence z

# --- physics.md, Material properties property table -----------------------------------------

HAMAKER_DEFAULT: float = 0.91e-20  #: latex-NaCl-glass Hamaker constant [J]
NU_DEFAULT: float = 0.9e-6  #: kinematic viscosity [m^2/s]
RHO_DEFAULT: float = 1000.0  #: fluid density, water [kg/m^3]
RHO_P_DEFAULT: float = 1050.0  #: particle density, polystyrene latex [kg/m^3]
G_DEFAULT: float = 9.81  #: gravitational acceleration magnitude [m/s^2]
RADIUS_DEFAULT: float = 0.5e-6  #: particle radius of the 1 um verification particle [m]
CONCENTRATION_DEFAULT: float = 0.01  #: NaCl molarity [mol/L]

#: NaCl molarity -> (zeta_particle, zeta_wall) [V], physics.md, Material properties.
ZETA_TABLE: dict[float, tuple[float, float]] = {
    0.1: (-0.014, -0.018),
    0.01: (-0.020, -0.023),
    0.001: (-0.024, -0.028),
}
