//! Particle shifting (Lind et al. 2012; in the form of Sun et al. 2017, delta+-SPH): every step
//! each fluid particle moves a little down the gradient of particle concentration,
//!
//! `dr_i = -4 h U dt sum_j V_j (1 + R (W_ij / W(dx))^n) grad_i W_ij`,  `R = 0.2`, `n = 4`,
//!
//! with `U` the largest flow speed, so that particles stay evenly spread where the flow shears
//! and stretches them. Without it the particles behind a moving finger clump and open voids and
//! the pressure on the object turns noisy. Solid particles count in the concentration, so no
//! particle is shifted into a wall. The shift is capped at a tenth of a spacing per step.
//!
//! **The shift is bounded** (since 0.4.2): `|dr_i| <= max(0.5 |v_i|, 0.25 U_driven) dt`, with
//! `U_driven` the fastest flow the scene's own drivers make (the hand's fastest point, the free
//! fall, a body force, a buoyant object: [`crate::sph::physics::driven_speed`]). The shift is not
//! transport, so it never carries a particle more than half as far as the particle moves
//! itself, or, in slow water, a quarter as far as the scene's fastest driven flow goes. Without
//! the bound it fed on itself at high body speeds (issue 33, item 3): a palm driven at 5, 8
//! and 10 m/s ended 3.6%, 7.4% and 7.6% off rest density with the fluid at 24-49 m/s (0.6% and
//! 18 m/s at 8 m/s with shifting off). The fluid beside the hand, where the concentration
//! gradient is steep, was shifted several times as far as it moved, squeezed and accelerated,
//! and its speed, as the next `U`, shifted every particle faster. Bounded, with the packed
//! start below and the hand's hinges filled (`bodies::hand_samples`), the palms end at 2.1%,
//! 2.75% and 3.2%. The floor is what slow water needs: with the own-motion bound alone (palms
//! 2.0-2.8%) the free-surface dipping pinch's mean moment moved from -0.0267 to +0.0178 N m/m
//! at 0.01 m and its ladder stopped settling (with the floor it is -0.0267 again); a floor of
//! half the driven speed leaves the 8 m/s palm at 4.6%. Before the hinges were filled, the
//! bound let a particle resting at the inner corner of a hinge of a finger one spacing thick,
//! between solid particles 1.4 spacings apart, end 0.23 spacings inside the finger: the
//! unbounded shift had been what held it off.
//! Tried and not kept, each measured on those palms and on immersed pinches against the
//! converged grid:
//! - `U` the particle's own speed (Lind et al.; Skillen et al. 2013): 3.3% at 8 m/s.
//! - `U` the fastest neighbour's relative speed (Galilean): 4.5%; the bound by that speed
//!   instead of the particle's own: 3.9-7.8%.
//! - The Taylor correction of velocity and density by the shift: 7.9% (no change).
//! - `U` bounded by the hand's speed at the step and each shift capped at `U dt` (before the
//!   packed start): the palms at 2.2% each, but on the immersed pinches at 5 mm SPH moved from
//!   9% to 39% (tilted) and from 23% to 43% (unequal speeds) away from the converged grid.
//! - Shifting off where the kernel sum is under a threshold, as at a free surface: 0.7-2.2% at
//!   0.9 but 3.6-12% at 0.85 and 0.95, a gate too sharp to trust.
//!
//! **The packed start** ([`pack_step`]). The tank is filled on a lattice, so beside a solid that
//! is not on the lattice (the object, the hand) the first fluid row stands 0.45 to 1.45
//! spacings from the outline instead of half a spacing: a gap the kernel sums show (0.87 on
//! average within 1.5 spacings of the tilted pinch's hand at 7 mm, about 0.97 once packed; 0.876
//! and 0.966 beside a tilted square at 2 cm), and which the run used to spend its first tenth
//! of a second closing (on that pinch 45% more fluid particles came within 1.5 spacings of the
//! hand over the first 0.15 s), the fluid falling onto the object while its moment was being
//! measured. Before the first step the fluid is moved down the same
//! concentration gradient, with the solids fixed and nothing else evolving, for a fixed number
//! of iterations (a packing by fictitious motion, as Colagrossi, Bouscasse, Antuono & Marrone
//! 2012 pack particles to a body's outline; theirs is driven by a background pressure). Within
//! a kernel's support of a free surface nothing is moved, so the water's outline stays where
//! the scene put it. A scene with shifting off keeps the plain lattice.

use crate::sph::fluid::Fluid;
use crate::units::{Real, Vec2};

const R: Real = 0.2;
const CAP: Real = 0.1;
/// The largest shift as a share of the particle's own displacement in the step...
const OWN_MOTION_SHARE: Real = 0.5;
/// ...or, where that is larger, as a share of the distance the scene's fastest driven flow
/// covers in the step.
const DRIVEN_SHARE: Real = 0.25;
/// The packing's pseudo-diffusivity per iteration, in units of `h^2`.
const PACKING_RATE: Real = 0.25;

/// The anti-clumping weight `1 + R (W / W(dx))^4` of one neighbour.
#[inline]
pub fn weight(w: Real, w_dx: Real) -> Real {
    let q = w / w_dx;
    1.0 + R * q * q * q * q
}

/// Moves every fluid particle by its shift for a step of `dt` at largest speed `u_max`, each
/// shift at most `max(0.5 |v_i|, 0.25 u_driven) dt` and a tenth of a spacing, `u_driven` the
/// fastest flow the scene's own drivers make ([`crate::sph::physics::driven_speed`]).
pub fn shift(fluid: &mut Fluid, h: Real, spacing: Real, u_max: Real, u_driven: Real, dt: Real) {
    let d = 4.0 * h * u_max * dt;
    let cap = CAP * spacing;
    let floor = DRIVEN_SHARE * u_driven;
    for ((x, g), v) in fluid.pos.iter_mut().zip(&fluid.shift_dir).zip(&fluid.vel) {
        let allowed = (OWN_MOTION_SHARE * v.length()).max(floor) * dt;
        *x += bounded(-*g * d, cap.min(allowed));
    }
}

/// One iteration of the packing before the first step: every fluid particle that `frozen`
/// leaves free moves by `-0.25 h^2` times its concentration gradient, at most a tenth of a
/// spacing.
pub fn pack_step(fluid: &mut Fluid, h: Real, spacing: Real, frozen: impl Fn(Vec2) -> bool) {
    let d = PACKING_RATE * h * h;
    let cap = CAP * spacing;
    for (x, g) in fluid.pos.iter_mut().zip(&fluid.shift_dir) {
        if !frozen(*x) {
            *x += bounded(-*g * d, cap);
        }
    }
}

/// `dr`, shortened to `cap` if longer.
#[inline]
fn bounded(dr: Vec2, cap: Real) -> Vec2 {
    let len = dr.length();
    if len > cap {
        dr * (cap / len)
    } else {
        dr
    }
}
