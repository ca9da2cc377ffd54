"""``pycolloid advise``: which physics a scene needs, and what it costs.

From a validated scene this computes the dimensionless numbers that decide
which terms matter (particle Reynolds, Stokes, Peclet, kappa*a, colloidal
force at the cutoff against gravity plus drag) and recommends a colloidal
cutoff and a time-step bound.  Everything comes from :mod:`pycolloid.physics`
(one implementation of each formula).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pycolloid import physics
from pycolloid.scene import Scene, splitting_clashes

#: Colloidal forces below this fraction of gravity plus drag are negligible.
NEGLIGIBLE_FRACTION = 0.01


@dataclass
class Advice:
    """Numbers and recommendations for one scene (SI units)."""

    diameter: float
    numbers: dict[str, float] = field(default_factory=dict)
    recommendations: list[str] = field(default_factory=list)
    recommended_cutoff_diameters: float | None = None
    recommended_dt: float | None = None

    def text(self) -> str:
        lines = [f"Representative particle: d = {self.diameter:.3g} m"]
        width = max(len(k) for k in self.numbers)
        lines += [f"  {key:<{width}} = {value:.4g}" for key, value in self.numbers.items()]
        lines.append("Recommendations:")
        lines += [f"  - {line}" for line in self.recommendations]
        return "\n".join(lines)


def representative_diameter(scene: Scene) -> float:
    """Mean diameter of the initial cloud, or of the injection."""
    if len(scene.particles):
        return float(np.mean(scene.particles.diameters))
    if scene.injection is not None:
        return scene.injection.diameter_mean
    raise ValueError("the scene has no particles and no injection")


def flow_speed(scene: Scene) -> float:
    """A characteristic fluid speed: the inlet velocity, else the initial one."""
    velocity = scene.fluid.inlet_velocity or scene.fluid.initial_velocity
    return float(np.linalg.norm(velocity))


def colloidal_force_magnitude(scene: Scene, h: np.ndarray, radius: float) -> np.ndarray:
    """|F_vdw + F_edl| at separations h, without cutoff or limit."""
    c, ph = scene.colloidal, scene.physics
    force = physics.colloidal_force(
        ph.van_der_waals, ph.double_layer, h, radius,
        hamaker=c.hamaker, wavelength=c.wavelength, concentration=c.concentration,
        zeta_p=c.zeta_particle, zeta_w=c.zeta_wall, valence=c.valence, T=c.T, eps_r=c.eps_r,
        cutoff=math.inf,
    )
    return np.abs(np.asarray(force))


def negligible_beyond(h: np.ndarray, magnitude: np.ndarray, reference: float) -> float | None:
    """Smallest h beyond which |F| stays below NEGLIGIBLE_FRACTION * reference."""
    large = np.nonzero(magnitude >= NEGLIGIBLE_FRACTION * reference)[0]
    if large.size == 0:
        return None
    last = large[-1]
    return float(h[min(last + 1, h.size - 1)])


def advise(scene: Scene) -> Advice:
    fluid, run = scene.fluid, scene.run
    d = representative_diameter(scene)
    a = d / 2
    mu = fluid.nu * fluid.rho
    g = float(np.linalg.norm(fluid.gravity))
    u_settle = abs(physics.stokes_terminal_velocity(d, scene.particles.rho_p, fluid.rho, fluid.nu, g)) if g else 0.0
    speed = flow_speed(scene)
    length = float(min(scene.geometry.lengths))
    tau_p = physics.particle_relaxation_time(d, scene.particles.rho_p, fluid.rho, fluid.nu)
    diffusivity = physics.stokes_einstein(d, mu, T=scene.colloidal.T)
    weight = abs(physics.particle_weight(a, scene.particles.rho_p, fluid.rho, g))
    slip = max(u_settle, 1e-300)
    drag = 3 * math.pi * mu * d * slip  # Stokes drag at the settling slip
    reference = weight + drag
    cells = np.array(scene.mesh.cells, dtype=float)
    cell_size = float(np.min(np.array(scene.geometry.lengths) / cells))

    advice = Advice(d)
    n = advice.numbers
    n["particle Reynolds (settling slip)"] = physics.reynolds(slip, d, fluid.nu)
    n["Stokes number tau_p U / L"] = tau_p * speed / length
    n["relaxation time tau_p [s]"] = tau_p
    n["dt / tau_p"] = run.dt / tau_p
    n["Peclet (flow) U a / D"] = speed * a / diffusivity
    n["Peclet (settling) u_t a / D"] = u_settle * a / diffusivity
    n["gravity (net weight) [N]"] = weight
    n["Stokes settling velocity [m/s]"] = u_settle
    n["particle Courant U dt / cell"] = speed * run.dt / cell_size
    rec = advice.recommendations

    if scene.physics.colloidal_on:
        kappa = physics.debye_kappa(scene.colloidal.concentration, scene.colloidal.valence,
                                    scene.colloidal.T, scene.colloidal.eps_r)
        n["kappa a"] = kappa * a
        n["Debye length [m]"] = 1 / kappa
        h = np.geomspace(1e-10, 20 * d, 2000)
        magnitude = colloidal_force_magnitude(scene, h, a)
        cutoff_h = scene.colloidal.cutoff * d
        n["|F_colloidal| at cutoff / (gravity + drag)"] = float(
            colloidal_force_magnitude(scene, np.array([cutoff_h]), a)[0] / reference
        )
        beyond = negligible_beyond(h, magnitude, reference)
        if beyond is None:
            rec.append("colloidal forces stay below 1% of gravity + drag everywhere: switch them off")
        else:
            advice.recommended_cutoff_diameters = beyond / d
            rec.append(
                f"cutoff = {beyond / d:.3g} d ({beyond:.3g} m): beyond it |F_colloidal| < 1% of gravity + drag "
                f"(scene uses {scene.colloidal.cutoff:g} d)"
            )
        # Near-wall accuracy: a step should not cross more than a tenth of the Debye length
        approach = max(u_settle, 1e-300)
        dt_debye = 0.1 / kappa / approach
        advice.recommended_dt = dt_debye
        rec.append(f"near-wall accuracy: dt <= 0.1 Debye length / settling speed = {dt_debye:.3g} s")
    if speed > 0:
        dt_courant = cell_size / speed
        advice.recommended_dt = min(advice.recommended_dt or math.inf, dt_courant)
        rec.append(f"particle Courant number <= 1: dt <= {dt_courant:.3g} s")
    if n["Stokes number tau_p U / L"] < 1e-3:
        rec.append("Stokes number << 1: particles follow the flow; inertia is negligible (implicit drag handles any dt)")
    rec.append(_brownian_advice(scene, n["Peclet (settling) u_t a / D"], diffusivity))
    residence = residence_time(scene)
    n["residence time [s]"] = residence
    in_flight = injected_in_domain(scene, residence)
    n["injected particles in the domain"] = in_flight
    loading = mass_loading(scene, in_flight)
    n["particle mass loading"] = loading
    what = "seeded and injected particles" if scene.injection is not None else "seeded particles"
    if loading < 1e-3:
        rec.append(f"mass loading {loading:.2g} < 1e-3 ({what}): one-way coupling is enough")
    else:
        rec.append(f"mass loading {loading:.2g} ({what}): two-way coupling may matter")
    rec += acceleration_advice(scene)  # what the scene's accelerations do
    rec += _accelerations(scene, residence, diffusivity, u_settle)  # what it could do besides
    rec += splitting_advice(scene)
    return advice


def _brownian_advice(scene: Scene, peclet: float, diffusivity: float) -> str:
    on = scene.physics.brownian
    if peclet < 10:
        return (f"settling Peclet < 10: Brownian motion matters (D = {diffusivity:.3g} m^2/s); "
                + ("it is on" if on else "switch it on: [physics] brownian = true"))
    return ("settling Peclet >= 10: Brownian motion is a small correction"
            + ("; it is on (it costs a random kick per particle-step)" if on else ""))


#: The thesis's time step [s]: a run above it relies on the near-wall sub-steps.
THESIS_DT = 1e-4


def acceleration_advice(scene: Scene) -> list[str]:
    """What the scene's accelerations do: steady flow frozen, supply layer, large steps (solver log lines too)."""
    lines = []
    fluid, inj, ph = scene.fluid, scene.injection, scene.physics
    if fluid.frozen:
        lines.append("fluid frozen as written (fluid.frozen): never solved")
    elif fluid.solve_every_step:
        lines.append("fluid solved at every step (fluid.solve_every_step): never frozen")
    elif fluid.inlet_velocity is not None or any(fluid.initial_velocity):
        step = f" at steady_dt = {fluid.steady_dt:g} s" if fluid.steady_dt else ""
        lines.append(f"fluid solved until steady{step}, then frozen (solveFluid auto: residuals < 1e-4, "
                     "max|dU| < 1e-7 max|U| per step over 5 steps)"
                     + ("; solved again while the two-way source exceeds 1e-3 of max|grad p|"
                        if ph.coupling == "twoWay" else ""))
    if inj is not None and inj.supply_layer is not None:
        lines.append(f"supply layer: surfaces within {inj.supply_layer:.3g} m of a wall, "
                     f"{inj.supply_fraction:.4g} of the inflow ({inj.rate * inj.supply_fraction:.4g} of "
                     f"{inj.rate:.4g} particles/s); deposition from beyond it {inj.supply_leak:.2g}")
    if scene.run.dt > THESIS_DT and ph.sub_stepping and ph.colloidal_on:
        lines.append(f"dt = {scene.run.dt:g} s ({scene.run.dt / THESIS_DT:.3g} x the thesis's 1e-4 s): the near-wall "
                     "sub-steps resolve the DLVO range, Brownian kicks and the hindered mobilities"
                     + ("; Brownian-bridge capture test on" if ph.brownian_bridge else ""))
    return lines


def injection_rate(scene: Scene) -> float:
    """Particles injected per second: the Poisson rate, or the mean count per step over dt."""
    inj = scene.injection
    if inj is None:
        return 0.0
    return inj.rate if inj.model == "poisson" else inj.count_mean / scene.run.dt


def local_speed(scene: Scene, point: np.ndarray) -> float:
    """The fluid speed at ``point``: in a channel the developed plane Poiseuille profile of the mean
    speed U across the walls' gap, u = 6 U eta (1 - eta) with eta = y / gap; elsewhere U."""
    speed = flow_speed(scene)
    walls = scene.geometry.walls()
    if scene.geometry.kind != "channel" or not walls:
        return speed
    axis = walls[0].axis
    gap = float(scene.geometry.lengths[axis])
    y = min(max(float(point[axis]) - float(scene.geometry.lower[axis]), 0.0), gap)
    return float(physics.poiseuille_profile(y, gap, speed))


def residence_time(scene: Scene) -> float:
    """How long an injected particle stays: from the injection box's centre to the far end of the
    domain along the flow, at the fluid speed there; at most the run (nothing carries it out)."""
    run_span = scene.run.end_time - scene.run.start_time
    speed = flow_speed(scene)
    if speed <= 0:
        return run_span
    velocity = np.asarray(scene.fluid.inlet_velocity or scene.fluid.initial_velocity, dtype=float)
    direction = velocity / speed
    if scene.injection is not None:
        start = (np.asarray(scene.injection.box_min) + np.asarray(scene.injection.box_max)) / 2
    else:
        start = scene.geometry.lower
    far = np.where(direction > 0, scene.geometry.upper, scene.geometry.lower)
    with np.errstate(divide="ignore", invalid="ignore"):
        along = np.where(direction != 0, (far - start) / direction, np.inf)
    distance, there = float(np.min(along)), local_speed(scene, start)
    return min(distance / there, run_span) if there > 0 else run_span


def injected_in_domain(scene: Scene, residence: float) -> float:
    """Injected particles in the domain at the steady state: rate x the time each stays, capped by how
    long the injection lasts (Little's law, N = rate x residence time)."""
    inj = scene.injection
    if inj is None:
        return 0.0
    window = max(min(inj.end, scene.run.end_time) - max(inj.start, scene.run.start_time), 0.0)
    return injection_rate(scene) * min(residence, window)


def mass_loading(scene: Scene, injected: float = 0.0) -> float:
    """Particle mass over fluid mass in the domain: the seeded cloud plus ``injected`` particles of the
    injection's mean diameter."""
    volume = float(np.prod(scene.geometry.lengths))
    particle_volume = float(np.sum(math.pi * scene.particles.diameters**3 / 6))
    if scene.injection is not None:
        particle_volume += injected * math.pi * scene.injection.diameter_mean**3 / 6
    return particle_volume * scene.particles.rho_p / (volume * scene.fluid.rho)


def _accelerations(scene: Scene, residence: float, diffusivity: float, u_settle: float) -> list[str]:
    """Savings that leave the answer unchanged: a steady flow solved once, injection in the supply layer."""
    out = []
    one_way = scene.physics.coupling == "oneWay"
    if scene.fluid.frozen:
        out.append("steady flow: the fluid is frozen (not solved): the particles' cost only")
    elif one_way and scene.fluid.profile == "poiseuille":
        out.append("steady flow: one-way coupling in a developed Poiseuille flow: [fluid] frozen = true "
                   "skips the fluid solve of every step")
    elif one_way:
        out.append("steady flow: with one-way coupling the flow does not depend on the particles; once it is "
                   "steady, [fluid] profile = \"poiseuille\" and frozen = true skip the fluid solve of every step")
    inj = scene.injection
    walls = scene.geometry.walls()
    if inj is not None and inj.supply_layer is None and scene.physics.adsorption and walls:
        # Within a residence time a particle reaches a wall only from within the supply layer:
        # diffusion sqrt(2 D t) (Einstein) plus settling u_t t, plus its radius
        a = inj.diameter_mean / 2
        layer = (math.sqrt(2 * diffusivity * residence) if scene.physics.brownian else 0.0) + u_settle * residence + a
        axis = walls[0].axis
        span = float(inj.box_max[axis] - inj.box_min[axis])
        if span > 0:
            sides = len({p.face for p in walls if p.axis == axis})
            reachable = min(sides * layer / span, 1.0)
            if reachable < 0.5:
                out.append(f"supply layer: within the residence time ({residence:.3g} s) only particles within "
                           f"{layer:.3g} m of a wall can reach it; injecting in that layer instead of the "
                           f"{span:.3g} m of the box saves {100 * (1 - reachable):.3g} % of the particles "
                           "(the deposits then stand for the box's, scaled by the layer's share of the flux)")
            else:
                out.append(f"supply layer: the injection box ({span:.3g} m across) lies within reach of the walls "
                           f"({layer:.3g} m in the residence time {residence:.3g} s): no saving")
    return out


#: Importance splitting pays from about this barrier [kT] up: on the attachment scene it was 0.2x as efficient as
#: no splitting at 6.4 kT, 3x at 8.0 kT and 30x at 9.7 kT (docs/attachment.md)
SPLITTING_BARRIER_KT = 7.5
#: The copies a crossing particle makes: 4 levels of 4 (docs/attachment.md)
SPLITTING_GAIN = 256.0


def splitting_advice(scene: Scene) -> list[str]:
    """Whether importance splitting across the wall's energy barrier pays (docs/physics.md, Importance
    splitting), with the levels of :func:`pycolloid.splitting.barrier_levels`; nothing without a barrier or
    without what splitting needs (Brownian motion, adsorption at a wall)."""
    from pycolloid.physics.deposition import barrier_table
    from pycolloid.splitting import barrier_levels

    ph = scene.physics
    if not (ph.colloidal_on and ph.brownian and ph.adsorption and scene.geometry.walls()):
        return []
    (row,) = barrier_table(scene, [scene.colloidal.concentration])
    barrier = row.barrier_kT if row.barrier_kT is not None else -math.inf
    where = f"{barrier:.3g} kT barrier at h = {row.position:.3g} m" if row.position is not None else "no barrier"
    if ph.splitting:
        if barrier < SPLITTING_BARRIER_KT:
            return [f"importance splitting is on at a {where}: below {SPLITTING_BARRIER_KT:g} kT it was measured "
                    "less efficient than none (0.2x at 6.4 kT, docs/attachment.md); [physics] splitting = false"]
        return [f"importance splitting on at a {where}: captures are weighted (Particles.weight; "
                "pycolloid.splitting.weighted_count gives their error)"]
    levels = barrier_levels(scene, SPLITTING_GAIN) if barrier >= SPLITTING_BARRIER_KT else None
    if levels is None:
        return []
    keys = ", ".join(f"{k} = {str(v).lower() if isinstance(v, bool) else f'{v:.4g}'}"
                     for k, v in levels.physics_keys().items())
    clashes = splitting_clashes(ph)
    return [f"rare captures: a {where} turns most approaches back; importance splitting across it ([physics] "
            f"{keys}) was 3x as efficient as none at 8 kT and 30x at 9.7 kT (docs/attachment.md); serial runs only"
            + (f"; it needs {', '.join(clashes)} off" if clashes else "")]
