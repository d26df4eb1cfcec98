//! The incompressible flow on the grid and its time step: Heun's predictor-corrector (second
//! order in time, two projections per step), each stage blended with the solids and projected
//! onto divergence-free fields.
//!
//! With `R(u)` the convection and viscosity ([`super::advection`]), `w` the faces' blend weight
//! (below), `V` the solids' velocity and `P(.)` the projection `u - w grad phi`,
//! `div(w grad phi) = div u`:
//! ```text
//! u1    = P( w (u0 + dt (R(u0) + g)) + (1 - w) V )                      phi1
//! u_new = P( w (u0 + u1 + dt (R(u1) + g)) / 2 + (1 - w) V )             phi2
//! ```
//! The pressure over the step is `p = rho (phi1 / 2 + phi2) / dt`. The solids' forcing on the
//! fluid is what the blend adds to the pure-fluid update with the same pressures,
//! `u_new - [u0 + dt/2 (R(u0) + R(u1) + 2 g) - grad phi1 / 2 - grad phi2]`, non-zero only
//! where `w < 1`; its sum over the faces a solid owns is that solid's load with the sign
//! reversed (the immersed-boundary cross-check of the surface integral).
//!
//! **The blend weight: a penalisation whose strength does not depend on the step.** With
//! `w = mu0`, the fluid fraction (zeroth-order BDIM, Weymouth & Yue 2011), each step pulls
//! the band's velocity a fixed share `1 - mu0` of the way to the solid's, whatever the step;
//! at rest that balances `(1 - mu0)(u - V) = mu0 dt a`, so the band is a porous layer whose
//! permeability goes as `dt`, and halving the step makes the solids effectively thicker:
//! measured on an asymmetric pinch at 5 mm cells, the mean moment moved by 32% from CFL 0.5 to
//! 0.125, and the turning plate's added inertia from 19% to 24% too high. Here the band is
//! instead the Brinkman penalisation `du/dt = ... - chi (u - V) / tau` with the mask
//! `chi = (1 - mu0) / mu0` (infinite in the solid) and a relaxation time `tau` fixed in
//! physical time ([`Flow::relaxation_time`]), treated implicitly with the pressure (Angot,
//! Bruneau & Fabrie 1999; Kolomenskiy & Schneider 2009): over a step `dt`,
//! `u = (u* - dt grad p + a V) / (1 + a)` with `a = chi dt / tau`, which is the blend above
//! with `w = 1 / (1 + a) = mu0 / (mu0 + (1 - mu0) dt / tau)` both in the blend and as the
//! projection's coefficient. At `dt = tau` it is zeroth-order BDIM (to rounding); as `dt -> 0` it
//! converges to one semi-discrete equation, so refining the step at a fixed cell converges
//! (measured: the same pinch within 0.8% from CFL 0.5 to 0.125, the plate within 0.1%). The
//! solid's inside (`mu0 = 0`) stays exactly rigid at every step. The first-order BDIM term
//! `mu1 n . grad(u* - V)` (Maertens & Weymouth 2015), carried into the penalised blend as
//! `(1 - w) / (1 - mu0)` of itself (so that it is BDIM's at `dt = tau` and converges as the step
//! shrinks: measured within 0.9% from CFL 0.5 to 0.125 at 5 mm), is [`Immersion::FirstOrder`],
//! the blend of solids sampled with `FaceSolids::sample_for(.., Immersion::FirstOrder)`:
//! the 3D grid's since 0.4.15 (`run3d::IMMERSION_3D`), not the 2D grid's. In 2D it helps the
//! validation bodies (the accelerated circle's added mass 6.7% high at 5 mm against 9.0%;
//! Schafer-Turek's surface-integral drag 0.7% low against 2.8%, its lift of the right sign) but not
//! the product's moments: on the four study scenes the placements' means at 5 mm drop by 6-7% and
//! at 1.8 mm by 2.5-3.2%, so 5 mm sits 11-16% from 1.8 mm against 7-14% (the moving-hand scenes;
//! their moments converge from below), and the forcing's Schafer-Turek drag goes 4.4% low. In 3D
//! both hands' moments converge from above, and the same drop brings the pinch at 5 mm from 34%
//! to 15-21% of its limit (docs/3d.md). Routes weighed and not taken: direct forcing at the
//! surface (Uhlmann 2005; Breugem 2012) needs Lagrangian markers spread and interpolated as the
//! hand moves; keeping `mu0` as the projection's coefficient with the fixed-rate blend (the
//! pressure seeing the unsmeared body) left 2% between CFL 0.5 and 0.125 on the pinch and the
//! plate 16% too heavy at 5 mm, against 0.2% and 10% here with the same speed scale and step
//! limit (measured before the loads were held over their step).

use super::advection::{self, Unknowns};
use super::field::{for_each_index, for_each_row, shifted, Array, Boundaries, Layout, Velocity};
use super::immersed::{FaceSolids, Immersion};
use super::poisson::{Poisson, SolveReport};
use crate::units::Real;
use std::time::{Duration, Instant};

/// Relative residual of the corrector's pressure solve, whose field is the step's result.
/// Measured on 15 scenes of the approach dataset at grid `standard`, against 1e-8: the mean
/// moments move by at most 2.8e-7 of themselves and the final ones by 6.2e-8 (the preset is 2%
/// from converged), the cells' volume error per step stays under 1.5e-7, and the solves take
/// about 15% fewer iterations (1208 against 1414 in one run). 1e-5 would save 8% more but lets
/// the volume error pass 1e-6 per step, over what the tests allow.
pub const POISSON_TOLERANCE: Real = 1e-6;
/// Relative residual of the predictor's solve: its field only feeds the corrector, which
/// projects again, so its error does not reach the result's divergence; it reaches the moment
/// only through the corrector's convection of the predicted field. Measured on 11 scenes of the
/// approach dataset at grid `standard`: 1e-4 instead of 1e-5 takes 6.8-8.0 iterations per step
/// instead of 8.6-10.0 and moves the moments by at most 1.8e-5 of themselves. 1e-3 would save
/// two more (moments within 8.7e-5) but breaks the mirror symmetry of a symmetric scene by
/// 1.8e-6 of the gross moment, over the 1e-6 the symmetry tests allow.
pub const PREDICTOR_TOLERANCE: Real = 1e-4;
/// Smallest Poisson coefficient of a face (its fluid fraction otherwise). Deep inside a solid
/// the coefficient would be 0 and its cells cut off; but where two solids or two links meet,
/// the sampled rigid velocities jump, the cut-off cells hold a net source, and the open
/// region's problem would be incompatible (the excess spread over the whole tank as a spurious
/// divergence). With a floor the interior takes part and absorbs the jump itself: the whole box
/// is one closed Neumann problem, compatible by construction.
pub const MIN_COEFFICIENT: Real = 1e-3;

/// A face's Poisson coefficient: its fluid fraction, at least [`MIN_COEFFICIENT`].
fn coefficient(mu: Real) -> Real {
    mu.max(MIN_COEFFICIENT)
}
/// The implicit penalisation's weight `1 / (1 + a)`, `a = r (1 - mu0) / mu0`, of a face with
/// fluid fraction `mu0` over a step `r` times the relaxation time: 0 inside a solid, 1 in the
/// fluid, `mu0` itself at `r = 1`.
#[inline]
pub fn penalised_weight(mu0: Real, r: Real) -> Real {
    if mu0 <= 0.0 {
        0.0
    } else if mu0 >= 1.0 {
        1.0
    } else {
        mu0 / (mu0 + r * (1.0 - mu0))
    }
}

/// Most preconditioned CG iterations of one solve.
pub const POISSON_MAX_ITERATIONS: usize = 200;

/// What one step did.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepReport {
    pub poisson: [SolveReport; 2],
    /// Largest `|div u| dt` after the step: the volume a cell gains or loses per step, as a
    /// share of its own.
    pub volume_error: Real,
}

/// Time spent in each part of the step.
#[derive(Debug, Clone, Copy, Default)]
pub struct FlowTimings {
    pub convection: Duration,
    pub poisson: Duration,
    pub blend: Duration,
}

/// The state of the flow on `D`-dimensional cells, its pressure solved by `P`.
#[derive(Debug, Clone)]
pub struct GridFlow<const D: usize> {
    pub layout: Layout<D>,
    pub bc: Boundaries<D>,
    /// Kinematic viscosity (m^2/s).
    pub nu: Real,
    pub rho: Real,
    /// A uniform acceleration of the fluid (m/s^2).
    pub body_force: [Real; D],
    pub vel: Velocity<D>,
    /// The solids on the faces at the end of the step being taken.
    pub solids: FaceSolids<D>,
    /// Gauge pressure at the cell centres over the last step (Pa), row-major (axis 0 fastest).
    pub pressure: Vec<Real>,
    /// The solids' forcing of the last step (velocity change on each face, m/s).
    pub forcing: Velocity<D>,
    phi: [Vec<Real>; 2],
    pub timings: FlowTimings,
    /// The band's relaxation time `tau` (s): the penalisation's strength per unit time, the
    /// same whatever the step. `None` relaxes by `1 - mu0` per step (`tau = dt`: zeroth-order
    /// BDIM, whose answer depends on the step).
    pub relaxation_time: Option<Real>,
    /// The blend weight `w` of the last step on every face (the fluid fraction `mu0` when
    /// `relaxation_time` is `None`).
    pub weight: Velocity<D>,
}

/// The 2D flow.
pub type Flow = GridFlow<2>;
/// The 3D flow.
pub type Flow3 = GridFlow<3>;

impl<const D: usize> GridFlow<D> {
    /// A fluid at rest with no solids.
    pub fn new(layout: Layout<D>, bc: Boundaries<D>, nu: Real, rho: Real) -> GridFlow<D> {
        let n = layout.cells();
        GridFlow {
            layout,
            bc,
            nu,
            rho,
            body_force: [0.0; D],
            vel: Velocity::zeros(&layout),
            solids: FaceSolids::none(&layout),
            pressure: vec![0.0; n],
            forcing: Velocity::zeros(&layout),
            phi: [vec![0.0; n], vec![0.0; n]],
            timings: FlowTimings::default(),
            relaxation_time: None,
            weight: FaceSolids::none(&layout).mu,
        }
    }

    /// The unknown faces of each component: all but the walls normal to its own axis.
    fn unknowns(&self) -> [Unknowns<D>; D] {
        let n = self.layout.n;
        std::array::from_fn(|c| {
            let mut lo = [0; D];
            if !self.bc.periodic[c] {
                lo[c] = 1;
            }
            Unknowns { lo, hi: n }
        })
    }

    /// Calls `f(p, len)` on every row of unknown faces of component `c` along axis 0.
    fn each_unknown_row(&self, c: usize, f: impl FnMut([isize; D], usize)) {
        let k = self.unknowns()[c];
        for_each_row(k.lo.map(|x| x as isize), k.hi.map(|x| x as isize), f);
    }

    /// The convective outflow at the upper x side of a channel, `du/dt + U du/dx = 0` with `U`
    /// the mean inflow, corrected to carry exactly the inflow's volume; one value per row
    /// across it, as the inflow's profile.
    fn outflow(&self, u0: &Array<D>, dt: Real) -> Option<Vec<Real>> {
        let inflow = self.bc.inflow.as_ref()?;
        let l = self.layout;
        let nx = l.n[0] as isize;
        let rows = inflow.len() as Real;
        let mean_in = inflow.iter().sum::<Real>() / rows;
        let c = (mean_in * dt / l.h[0]).clamp(0.0, 1.0);
        let mut hi = l.n.map(|n| n as isize);
        let mut lo = [0; D];
        lo[0] = nx;
        hi[0] = nx + 1;
        let mut out = Vec::with_capacity(inflow.len());
        for_each_index(lo, hi, |p| {
            out.push(u0.get(p) - c * (u0.get(p) - u0.get(shifted(p, 0, -1))))
        });
        // The same volume out as in: a uniform correction of the outflow profile.
        let excess = (inflow.iter().sum::<Real>() - out.iter().sum::<Real>()) / rows;
        out.iter_mut().for_each(|u| *u += excess);
        Some(out)
    }

    /// The blend weight `w = mu0 / (mu0 + (1 - mu0) dt / tau)` of a step `dt` on every face.
    fn blend_weight(&self, dt: Real) -> Velocity<D> {
        let mut w = self.solids.mu.clone();
        if let Some(tau) = self.relaxation_time {
            let r = dt / tau;
            for a in w.c.iter_mut() {
                a.data.iter_mut().for_each(|m| *m = penalised_weight(*m, r));
            }
        }
        w
    }

    /// The first-order term of every band face, `share mu1 n . grad (fluid - V)` (central
    /// differences), before the blend changes `fluid`. `share = (1 - w) / (1 - mu0)`, at most
    /// 1: the part of a zeroth-order blend the penalised one applies this step, so that the term
    /// relaxes with the band (1 at `dt = tau`, and `dt / (mu0 tau)` for short steps) instead of
    /// being added in full however many steps a time interval is cut into.
    fn first_order_terms(&self, fluid: &Velocity<D>) -> Vec<Real> {
        let (s, l) = (&self.solids, &self.layout);
        s.band
            .iter()
            .map(|b| {
                let (f, v) = (&fluid.c[b.component], &s.velocity.c[b.component]);
                let slip = |p: [isize; D]| f.get(p) - v.get(p);
                let mut derivative = 0.0;
                for a in 0..D {
                    if b.moment[a] != 0.0 {
                        let (up, down) = (shifted(b.at, a, 1), shifted(b.at, a, -1));
                        derivative += b.moment[a] * (slip(up) - slip(down)) / (2.0 * l.h[a]);
                    }
                }
                let mu0 = s.mu.c[b.component].get(b.at);
                let w = self.weight.c[b.component].get(b.at);
                let share = if mu0 < 1.0 { ((1.0 - w) / (1.0 - mu0)).min(1.0) } else { 0.0 };
                share * derivative
            })
            .collect()
    }

    /// `w (fluid) + (1 - w) V` on the unknown faces (with the first-order term where the solids
    /// were sampled for [`Immersion::FirstOrder`]), the outflow set, ghosts filled.
    fn blend(&self, fluid: &mut Velocity<D>, outflow: &Option<Vec<Real>>) {
        let s = &self.solids;
        let w = &self.weight;
        let first_order = match s.immersion {
            Immersion::FirstOrder => self.first_order_terms(fluid),
            Immersion::ZerothOrder => Vec::new(),
        };
        for (c, a) in fluid.c.iter_mut().enumerate() {
            a.data
                .iter_mut()
                .zip(w.c[c].data.iter().zip(&s.velocity.c[c].data))
                .for_each(|(x, (m, v))| *x = m * *x + (1.0 - m) * v);
        }
        let unknowns = self.unknowns();
        for (b, term) in s.band.iter().zip(&first_order) {
            let k = unknowns[b.component];
            if (0..D).all(|a| b.at[a] >= k.lo[a] as isize && b.at[a] < k.hi[a] as isize) {
                let u = &mut fluid.c[b.component];
                u.put(b.at, u.get(b.at) + term);
            }
        }
        if let Some(out) = outflow {
            let l = self.layout;
            let mut hi = l.n.map(|n| n as isize);
            let mut lo = [0; D];
            lo[0] = l.n[0] as isize;
            hi[0] = lo[0] + 1;
            let mut values = out.iter();
            let u = &mut fluid.c[0];
            for_each_index(lo, hi, |p| u.put(p, *values.next().unwrap_or(&0.0)));
        }
        fluid.apply_boundaries(&self.layout, &self.bc);
    }

    /// The pressure operator `div(w grad .)` of the step's weights, with the coefficient floor.
    fn pressure_operator(&self) -> Poisson<D> {
        let l = self.layout;
        let faces = std::array::from_fn(|a| {
            let scale = l.face_area(a);
            let mut out = Vec::with_capacity(l.faces(a).iter().product());
            let w = &self.weight.c[a];
            for_each_row([0; D], l.faces(a).map(|n| n as isize), |p, len| {
                out.extend(w.from(p)[..len].iter().map(|w| coefficient(*w) * scale / l.h[a]))
            });
            out
        });
        Poisson::from_faces(l.n, self.bc.periodic, faces)
    }

    /// `-div u` integrated over each cell: `-sum_a (u_a(p + e_a) - u_a(p)) A_a`, `A_a` the face
    /// area.
    fn divergence_source(&self, vel: &Velocity<D>) -> Vec<Real> {
        let l = self.layout;
        let area: [Real; D] = std::array::from_fn(|a| l.face_area(a));
        let mut b = Vec::with_capacity(l.cells());
        for_each_row([0; D], l.n.map(|n| n as isize), |p, len| {
            let lower: [&[Real]; D] = std::array::from_fn(|a| &vel.c[a].from(p)[..len]);
            let upper: [&[Real]; D] =
                std::array::from_fn(|a| &vel.c[a].from(shifted(p, a, 1))[..len]);
            b.extend((0..len).map(|m| {
                let mut sum = (upper[0][m] - lower[0][m]) * area[0];
                for a in 1..D {
                    sum = sum + (upper[a][m] - lower[a][m]) * area[a];
                }
                -sum
            }));
        });
        b
    }

    /// Projects `vel` onto a divergence-free field: solves `div(mu grad phi) = div u` (warm
    /// started from `phi`), then `u -= mu grad phi`; returns how the solve went and `grad phi`.
    fn project(
        &mut self,
        poisson: &mut Poisson<D>,
        vel: &mut Velocity<D>,
        which: usize,
        tol: Real,
    ) -> (SolveReport, Velocity<D>) {
        let l = self.layout;
        let mut b = self.divergence_source(vel);
        let phi = &mut self.phi[which];
        // A solves -div(mu grad phi) = -div u, i.e. div(mu grad phi) = div u.
        let report = poisson.solve(&mut b, phi, tol, POISSON_MAX_ITERATIONS);
        let g = self.gradient(&self.phi[which]);
        let mu = &self.weight;
        for (c, u) in vel.c.iter_mut().enumerate() {
            // The gradient is zero off the unknown faces, so they alone change.
            u.data
                .iter_mut()
                .zip(g.c[c].data.iter().zip(&mu.c[c].data))
                .for_each(|(u, (g, m))| *u -= coefficient(*m) * g);
        }
        vel.apply_boundaries(&l, &self.bc);
        (report, g)
    }

    /// `grad phi` on the unknown faces of every component (zero elsewhere).
    fn gradient(&self, phi: &[Real]) -> Velocity<D> {
        let l = self.layout;
        // The cell index of `p`, wrapped into the box (periodic sides).
        let cell = |p: [isize; D]| l.cell_index(std::array::from_fn(|a| p[a].rem_euclid(l.n[a] as isize) as usize));
        let nx = l.n[0];
        let mut g = Velocity::zeros(&l);
        for c in 0..D {
            let gc = &mut g.c[c];
            let h = l.h[c];
            self.each_unknown_row(c, |p, len| {
                let row = gc.row_mut(p, len);
                let here = cell(p);
                if c == 0 {
                    // Along the row: the cell below is the previous one (the last across x).
                    let start = here - p[0] as usize;
                    for (m, g) in row.iter_mut().enumerate() {
                        let i = p[0] as usize + m;
                        let below = if i == 0 { nx - 1 } else { i - 1 };
                        *g = (phi[start + i] - phi[start + below]) / h;
                    }
                } else {
                    let below = cell(shifted(p, c, -1));
                    let (a, b) = (&phi[here..here + len], &phi[below..below + len]);
                    for m in 0..len {
                        row[m] = (a[m] - b[m]) / h;
                    }
                }
            });
        }
        g
    }

    /// `base + w dt (R + g)` on the unknown faces; other faces keep `base`'s values.
    fn explicit(&self, base: &Velocity<D>, r: &Velocity<D>, w: Real, dt: Real) -> Velocity<D> {
        let mut out = base.clone();
        let g = self.body_force;
        for c in 0..D {
            let (o, b, r) = (&mut out.c[c], &base.c[c], &r.c[c]);
            self.each_unknown_row(c, |p, len| {
                let (b, r) = (&b.from(p)[..len], &r.from(p)[..len]);
                for (m, o) in o.row_mut(p, len).iter_mut().enumerate() {
                    *o = b[m] + w * dt * (r[m] + g[c]);
                }
            });
        }
        out
    }

    /// What a step starts from and [`GridFlow::restore`] takes back: the velocity and the two
    /// pressure fields the solves start from. Everything else a step computes anew.
    pub fn saved_state(&self) -> (Velocity<D>, [Vec<Real>; 2]) {
        (self.vel.clone(), self.phi.clone())
    }

    /// Back to a [`GridFlow::saved_state`], to take the step again (a shorter one).
    pub fn restore(&mut self, (vel, phi): (Velocity<D>, [Vec<Real>; 2])) {
        self.vel = vel;
        self.phi = phi;
    }

    /// Advances the flow by `dt`; `self.solids` must already hold the solids at the step's end.
    pub fn step(&mut self, dt: Real) -> StepReport {
        let l = self.layout;
        self.weight = self.blend_weight(dt);
        let k = self.unknowns();
        self.vel.apply_boundaries(&l, &self.bc);
        let u0 = self.vel.clone();
        let outflow = self.outflow(&u0.c[0], dt);
        let t = Instant::now();
        let mut r0 = Velocity::zeros(&l);
        advection::rhs(&l, &u0, self.nu, k, &mut r0);
        self.timings.convection += t.elapsed();
        // Predictor.
        let t = Instant::now();
        let mut u1 = self.explicit(&u0, &r0, 1.0, dt);
        self.blend(&mut u1, &outflow);
        self.timings.blend += t.elapsed();
        let t = Instant::now();
        let mut poisson = self.pressure_operator();
        let (rep1, g1) = self.project(&mut poisson, &mut u1, 0, PREDICTOR_TOLERANCE);
        self.timings.poisson += t.elapsed();
        // Corrector.
        let t = Instant::now();
        let mut r1 = Velocity::zeros(&l);
        advection::rhs(&l, &u1, self.nu, k, &mut r1);
        self.timings.convection += t.elapsed();
        let t = Instant::now();
        let mut mean = u0.clone();
        for (m, a) in mean.c.iter_mut().zip(&u1.c) {
            m.data
                .iter_mut()
                .zip(&a.data)
                .for_each(|(m, a)| *m = 0.5 * (*m + a));
        }
        let mut u2 = self.explicit(&mean, &r1, 0.5, dt);
        self.blend(&mut u2, &outflow);
        self.timings.blend += t.elapsed();
        let t = Instant::now();
        let (rep2, g2) = self.project(&mut poisson, &mut u2, 1, POISSON_TOLERANCE);
        self.timings.poisson += t.elapsed();
        // Pressure over the step and the solids' forcing.
        let t = Instant::now();
        let scale = self.rho / dt;
        self.pressure = self.phi[0]
            .iter()
            .zip(&self.phi[1])
            .map(|(a, b)| scale * (0.5 * a + b))
            .collect();
        let g = self.body_force;
        let mut forcing = Velocity::zeros(&l);
        for (c, f) in forcing.c.iter_mut().enumerate() {
            let (new, old, ra, rb, ga, gb) =
                (&u2.c[c], &u0.c[c], &r0.c[c], &r1.c[c], &g1.c[c], &g2.c[c]);
            for k in 0..f.data.len() {
                f.data[k] = new.data[k] - old.data[k] - 0.5 * dt * (ra.data[k] + rb.data[k])
                    - dt * g[c]
                    + 0.5 * ga.data[k]
                    + gb.data[k];
            }
        }
        self.forcing = forcing;
        self.vel = u2;
        let volume_error = self.max_divergence() * dt;
        self.timings.blend += t.elapsed();
        StepReport {
            poisson: [rep1, rep2],
            volume_error,
        }
    }

    /// Largest `|div u|` over the cells open to the fluid (1/s).
    pub fn max_divergence(&self) -> Real {
        let l = self.layout;
        let (vel, mu) = (&self.vel, &self.solids.mu);
        let mut m: Real = 0.0;
        for_each_index([0; D], l.n.map(|n| n as isize), |p| {
            let mut open = 0.0;
            for a in 0..D {
                open = open + mu.c[a].get(p) + mu.c[a].get(shifted(p, a, 1));
            }
            if open > 0.0 {
                let rate = |a: usize| (vel.c[a].get(shifted(p, a, 1)) - vel.c[a].get(p)) / l.h[a];
                let mut d = rate(0);
                for a in 1..D {
                    d = d + rate(a);
                }
                m = m.max(d.abs());
            }
        });
        m
    }
}
