//! Tait's equation of state for weakly compressible water (Monaghan 1994; Batchelor 1967):
//! `p = B ((rho / rho0)^gamma - 1)` with `B = rho0 c0^2 / gamma`, so the sound speed at rest is
//! `c0`. The thesis used a stiffness `B = 1` Pa (eq. 6.13), far too soft for water: here `c0` is
//! at least ten times the largest flow speed, which keeps density within about 1% of rest.

use crate::units::Real;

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

impl Tait {
    pub fn new(rho0: Real, c0: Real, gamma: Real, background: Real) -> Self {
        Self {
            rho0,
            c0,
            gamma,
            b: rho0 * c0 * c0 / gamma,
            background,
        }
    }

    /// Pressure (Pa) at density `rho` (kg/m^3), background included.
    #[inline]
    pub fn pressure(&self, rho: Real) -> Real {
        self.b * ((rho / self.rho0).powf(self.gamma) - 1.0) + self.background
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
