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
//! **Known feedback at high speed (issue 33, item 3, open).** A palm driven at 5, 8 and 10 m/s
//! ends 3.6%, 7.4% and 7.6% off rest density with the fluid at 24-49 m/s (0.6% and 18 m/s at
//! 8 m/s with shifting off). Traced (2026-12-22): the worst particle sits 1.4-1.6 spacings from
//! the palm and two fingers' bases, in the pocket at a hinge, where the concentration gradient
//! is steep; its shift there is several times its own motion, so it is held back, squeezed and
//! accelerated, and its speed, as the next `U`, shifts every particle faster. Tried and not
//! kept, each measured on those palms and on immersed pinches against the converged grid:
//! - `U` the particle's own speed (Lind et al.; Skillen et al. 2013): 3.3% at 8 m/s.
//! - `U` the fastest neighbour's relative speed (Galilean): 4.5%.
//! - The Taylor correction of velocity and density by the shift: 7.9% (no change).
//! - `U` bounded by the hand's speed at the step (with the free fall, a body force's and a
//!   buoyant object's speed) and each shift capped at `U dt`: the palms at 2.2% each, but on
//!   the immersed pinches at 5 mm SPH moved from 9% to 39% (tilted) and from 23% to 43%
//!   (unequal speeds) away from the converged grid, and the unequal pinch ended 3.5% off
//!   rest: the squeezed flow there runs at 2-3 times the hand, and halving its shift hurts.
//!   Bounded at twice the hand's speed the palms end at 3.1-3.6%.
//! - `U` unchanged and each shift capped at half the hand's speed times `dt`: the palms at
//!   1.8-2.4%, but the tilted pinch at 7 and 5 mm 3.5% and 5.0% off rest, and the unequal
//!   pinch at 5 mm twice the grid's moment.
//! - Shifting off where the kernel sum is under a threshold, as at a free surface: 0.7-2.2% at
//!   0.9 but 3.6-12% at 0.85 and 0.95, a gate too sharp to trust.
//! - A start from a packed fill (2026-12-22; branch `wip/packed-fill`). The lattice fill leaves
//!   the first fluid row 0.45-1.45 spacings from any solid not on the lattice: within 1.5
//!   spacings of the tilted pinch's hand at 7 mm the kernel sums average 0.87, and over the
//!   first 0.15 s the fluid closes that gap (45% more particles come that near the hand) while
//!   the object's moment is measured. Packing the fill before the first step (50 iterations of
//!   this gradient, the solids fixed, the free-surface band frozen) raises the sums to about
//!   0.97 and leaves the dipping pinch nearly as it was (-0.0307, -0.0504, -0.0266, -0.0339,
//!   -0.0254 N m/m from 0.02 to 0.005 m; the same at 0.01 and 0.005), but alone it leaves
//!   the palms at 5.2%, 7.1% and 9.4% and moves the immersed SPH errors against the grid by
//!   noise-sized amounts both ways (mean moment `fast` 37%, `standard` 15%, `accurate` 63%).
//! - The packed fill and each shift bounded by half the particle's own displacement in the
//!   step: the palms at 2.0%, 2.4% and 2.8%, robust (2.2-2.7% at 8 m/s for 30 to 70 packing
//!   iterations), and SPH's mean moment on the immersed pinches nearer the grid (`fast` 32%,
//!   `standard` 12.5%, `accurate` 23%; the tilted pinch's converging, 32%, 9.8%, 3.5%, 2.2% from
//!   0.02 to 0.005 m). Not landed for two reasons. A particle slow beside a finger one spacing
//!   thick can no longer be shifted off it and ends 0.23 spacings inside the outline at the
//!   inner corner of a hinge, between solid particles 1.4 spacings apart
//!   (`thin_fingers_keep_the_fluid_out`): bounded at the whole displacement it stays out but the
//!   palms end at 4.7-6.5%, and a floor of the hand's speed gives 2.9-6.3%; what keeps it out
//!   is then the boundary's pressure, which the background sets (0.23 spacings in at the
//!   automatic 230 Pa, 0.12 at 1,000 Pa; at 4,000 Pa, a third of the stiffness `B`, the run's
//!   density strays 3.2%, past the trusted regime). And the free-surface
//!   dipping pinch's mean moment moves from -0.0267 to +0.0178 N m/m at 0.01 m, its ladder no
//!   longer settling (+0.046, +0.024, +0.018, -0.005, -0.007 from 0.02 to 0.005 m against
//!   -0.002, -0.056, -0.027, -0.028, -0.025), so its reported error would go from 4.8% to 342%:
//!   slow flows lose the shift that kept their particles ordered. Next: what holds the fluid off
//!   a thin finger without the shift (the hinge's solid sampling, the boundary's repulsion at a
//!   background pressure of 230 Pa), then the bound, re-measured on the dipping ladder.

use crate::fluid::Fluid;
use crate::units::{Real, Vec2};

const R: Real = 0.2;
const CAP: Real = 0.1;

/// The anti-clumping weight `1 + R (W / W(dx))^4` of one neighbour.
#[inline]
pub fn weight(w: Real, w_dx: Real) -> Real {
    let q = w / w_dx;
    1.0 + R * q * q * q * q
}

/// Moves every fluid particle by its shift for a step of `dt` at largest speed `u_max`.
pub fn shift(fluid: &mut Fluid, h: Real, spacing: Real, u_max: Real, dt: Real) {
    let d = 4.0 * h * u_max * dt;
    let cap = CAP * spacing;
    for (x, g) in fluid.pos.iter_mut().zip(&fluid.shift_dir) {
        let mut dr: Vec2 = -*g * d;
        let len = dr.length();
        if len > cap {
            dr *= cap / len;
        }
        *x += dr;
    }
}
