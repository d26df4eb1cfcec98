//! Tait's equation of state for weakly compressible water (Monaghan 1994; Batchelor 1967):
//! `p = B ((rho / rho0)^gamma - 1)` with `B = rho0 c0^2 / gamma`, so the sound speed at rest is
//! `c0`. The thesis used a stiffness `B = 1` Pa (eq. 6.13), far too soft for water: here `c0` is
//! at least ten times the largest flow speed, which keeps density within about 1% of rest.

use crate::scene::Scene;
use crate::units::Real;

/// Automatic background pressure: `rho0 (k v_body)^2`, several times the deepest suction
/// `rho v^2 / 2` of fluid squeezed out at a few times the fingers' speed.
const BACKGROUND_SPEED_FACTOR: Real = 5.0;
/// Slowest sound speed chosen automatically (m/s), for scenes whose bodies barely move.
const MIN_SOUND_SPEED: Real = 1.0;
/// With a free surface c0 is at least this many times the free-fall speed `sqrt(2 g H)` from
/// the highest water, so that the hydrostatic compression `g H / c0^2` stays under 0.5%.
const FALL_SPEED_FACTOR: Real = 10.0;

/// The free-fall speed from the highest water, `sqrt(2 g H)`; 0 for a full tank.
fn fall_speed(scene: &Scene) -> Real {
    (2.0 * crate::sph::effects::G * scene.water.top()).sqrt()
}

/// The speed a body force `g` on the water (`fluid.body_force`) gives it across the water's
/// extent along `g`, `sqrt(2 |g| L)`: its hydrostatic compression is `|g| L / c0^2`, so c0 ten
/// times this speed keeps it under 0.5% (Morris, Fox & Zhu 1997: `c0^2 >= |a| L / delta`). A
/// periodic direction builds no pressure and adds no length. 0 without a body force.
fn body_force_speed(scene: &Scene) -> Real {
    let Some(g) = scene.body_force else {
        return 0.0;
    };
    let magnitude = g.length();
    if magnitude == 0.0 {
        return 0.0;
    }
    let across_x = if scene.tank.periodic_x {
        0.0
    } else {
        scene.tank.width
    };
    let length = (g.x.abs() * across_x + g.y.abs() * scene.tank.height) / magnitude;
    (2.0 * magnitude * length).sqrt()
}

/// The speed a free object reaches under the water's body force (or gravity under a free
/// surface) from its density contrast, `sqrt(|g| D |rho_s - rho| / max(rho_s, rho))` over its
/// size `D`: the flow it drives moves about that fast, and c0 must stay ten times above it
/// (Monaghan 1994). 0 for a fixed or neutrally buoyant object.
fn buoyant_speed(scene: &Scene) -> Real {
    let g = match scene.body_force {
        Some(g) => g.length(),
        None if scene.water.has_free_surface() => crate::sph::effects::G,
        None => 0.0,
    };
    scene
        .object
        .as_ref()
        .map_or(0.0, |o| o.buoyant_speed(g, scene.density))
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tait {
    pub rho0: Real,
    /// Artificial sound speed c0 (m/s).
    pub c0: Real,
    pub gamma: Real,
    /// Stiffness `B = rho0 c0^2 / gamma` (Pa).
    pub b: Real,
    /// Background pressure `p_b` (Pa) added to every fluid pressure, so that the suction behind
    /// a moving finger never turns the absolute pressure negative: negative pressures make
    /// SPH particles clump and open voids (the tensile instability; Swegle et al. 1995). A
    /// uniform pressure exerts no net force on a closed body, so loads are reported with it
    /// removed.
    pub background: Real,
}

/// The largest flow speed a scene's own drivers make: the hand's fastest point `body_speed`,
/// the free fall from the highest water, a body force's speed and a free object's buoyant
/// speed (m/s).
pub fn driven_speed(scene: &Scene, body_speed: Real) -> Real {
    body_speed
        .max(fall_speed(scene))
        .max(body_force_speed(scene))
        .max(buoyant_speed(scene))
}

impl Tait {
    /// The equation of state chosen for a scene whose bodies move at up to `body_speed`: c0 is
    /// `numerics.sound_speed`, or `sound_speed_factor` times the body speed, at least ten times
    /// the free-fall speed under a free surface, ten times the speed a body force gives the
    /// water ([`body_force_speed`]) and ten times a free object's buoyant speed
    /// ([`buoyant_speed`]), and at least 1 m/s; the background pressure is
    /// `numerics.background_pressure`, or none under a free surface (the atmosphere is gauge
    /// zero there), or `rho0 (5 v_body)^2`.
    pub fn for_scene(scene: &Scene, rho0: Real, body_speed: Real) -> Tait {
        let n = &scene.numerics;
        let free_surface = scene.water.has_free_surface();
        let c0 = n.sound_speed.unwrap_or(
            (n.sound_speed_factor * body_speed)
                .max(FALL_SPEED_FACTOR * fall_speed(scene))
                .max(FALL_SPEED_FACTOR * body_force_speed(scene))
                .max(FALL_SPEED_FACTOR * buoyant_speed(scene))
                .max(MIN_SOUND_SPEED),
        );
        let background = n.background_pressure.unwrap_or(if free_surface {
            0.0
        } else {
            rho0 * (BACKGROUND_SPEED_FACTOR * body_speed).powi(2)
        });
        Tait::new(rho0, c0, n.eos_exponent, background)
    }

    pub fn new(rho0: Real, c0: Real, gamma: Real, background: Real) -> Self {
        Self {
            rho0,
            c0,
            gamma,
            b: rho0 * c0 * c0 / gamma,
            background,
        }
    }

    /// Pressure (Pa) at density `rho` (kg/m^3), background included. A whole exponent (the
    /// default 7) is taken by repeated multiplication, several times faster than `powf` and
    /// equal to it within a few units in the last place; the equation of state runs twice per
    /// particle and step.
    #[inline]
    pub fn pressure(&self, rho: Real) -> Real {
        let x = rho / self.rho0;
        let power = if self.gamma == self.gamma.round() && (1.0..=16.0).contains(&self.gamma) {
            x.powi(self.gamma as i32)
        } else {
            x.powf(self.gamma)
        };
        self.b * (power - 1.0) + self.background
    }

    /// Density (kg/m^3) at pressure `p` (Pa, background included); clamped near a vacuum.
    #[inline]
    pub fn density(&self, p: Real) -> Real {
        let x = (1.0 + (p - self.background) / self.b).max(1e-6);
        self.rho0 * x.powf(1.0 / self.gamma)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_and_sound_speed() {
        let eos = Tait::new(1000.0, 2.0, 7.0, 50.0);
        for rho in [990.0, 1000.0, 1013.0] {
            assert!((eos.density(eos.pressure(rho)) - rho).abs() < 1e-9);
        }
        // dp/drho at rest is c0^2.
        let eps = 1e-4;
        let c2 = (eos.pressure(1000.0 + eps) - eos.pressure(1000.0 - eps)) / (2.0 * eps);
        assert!((c2 - 4.0).abs() < 1e-6);
    }
}
