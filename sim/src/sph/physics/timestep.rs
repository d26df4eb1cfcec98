//! The variable time step: the CFL limit on sound and flow speed and the force limit
//! (Monaghan 1992; Morris et al. 1997), `dt = C min(h / (c0 + v_max), sqrt(h / a_max))`.

use crate::units::Real;

/// The largest stable step for smoothing length `h`, sound speed `c0`, the largest particle
/// speed `v_max` and acceleration `a_max`, with safety factor `cfl`.
pub fn stable_time_step(cfl: Real, h: Real, c0: Real, v_max: Real, a_max: Real) -> Real {
    let acoustic = h / (c0 + v_max);
    let force = if a_max > 0.0 {
        (h / a_max).sqrt()
    } else {
        Real::INFINITY
    };
    cfl * acoustic.min(force)
}
