//! Compliance (thesis section 4.3.8, figures 4.12-4.13): damped springs in place of the rigid
//! connection of "solidified fluid" particles.
//!
//! - [`SurfaceSprings`] (`object.compliance`): the object's outermost particle layer is a
//!   spring network, each particle tied to its rest position (the rigid core behind it) and
//!   to its surface neighbours within 1.5 spacings, every spring of stiffness `k` and damping
//!   `c`, loaded by the fluid's force on the particle. The inner layers stay rigid.
//! - [`FlexibleFingers`] (`hand.compliance`): each distal link turns about its joint by a
//!   deflection `phi` on a torsion spring `K = k L^2`, `C = c L^2` (`k`, `c` the fingertip's
//!   lateral stiffness and damping, `L` the distal length), loaded by the fluid's moment about
//!   the joint; its inertia is that of the link as solidified water. The inertial load of the
//!   prescribed motion on the spring is neglected (the joints turn at constant speed after the
//!   start ramp).
//!
//! Both are integrated by backward Euler, `(M + dt C + dt^2 K) v' = M v + dt (F - K u)`, which
//! is stable for any stiffness and time step (the stiff spring modes are damped, not resolved),
//! so a stiff setting cannot blow up the step; the network's system is symmetric positive
//! definite and solved by conjugate gradients.

use super::{Effect, World};
use crate::hand::{Hand, LinkState, LEFT_DISTAL, LINK_COUNT, RIGHT_DISTAL};
use crate::result::{Deformation, SimResult};
use crate::scene::Compliance;
use crate::units::{cross, Real, Vec2};

/// Surface neighbours closer than this many spacings are joined by a spring.
const SPRING_REACH: Real = 1.5;
/// Relative residual at which the conjugate-gradient solve stops.
const CG_TOLERANCE: Real = 1e-10;

pub struct SurfaceSprings {
    spring: Compliance,
    /// Indices of the spring particles among the solids, their rest positions and masses.
    particles: Vec<usize>,
    rest: Vec<Vec2>,
    mass: Vec<Real>,
    /// Springs between surface particles `(a, b, unit rest direction)`, by local index.
    links: Vec<(usize, usize, Vec2)>,
    displacement: Vec<Vec2>,
    velocity: Vec<Vec2>,
    max_displacement: Real,
}

impl SurfaceSprings {
    pub fn new(spring: Compliance) -> Self {
        Self {
            spring,
            particles: Vec::new(),
            rest: Vec::new(),
            mass: Vec::new(),
            links: Vec::new(),
            displacement: Vec::new(),
            velocity: Vec::new(),
            max_displacement: 0.0,
        }
    }

    /// `y = L x`, `L u = u + sum_springs ((u_a - u_b) . e) e`: the anchor springs and the
    /// network's axial springs per unit stiffness.
    fn structure(&self, x: &[Vec2], y: &mut [Vec2]) {
        y.copy_from_slice(x);
        for &(a, b, e) in &self.links {
            let f = e * (x[a] - x[b]).dot(e);
            y[a] += f;
            y[b] -= f;
        }
    }

    /// Solves `(M + s L) v = rhs` by conjugate gradients from the guess in `v`.
    fn solve(&self, s: Real, rhs: &[Vec2], v: &mut [Vec2]) {
        let n = rhs.len();
        let apply = |x: &[Vec2], y: &mut [Vec2]| {
            self.structure(x, y);
            for k in 0..n {
                y[k] = y[k] * s + x[k] * self.mass[k];
            }
        };
        let dot = |a: &[Vec2], b: &[Vec2]| a.iter().zip(b).map(|(p, q)| p.dot(*q)).sum::<Real>();
        let mut ax = vec![Vec2::ZERO; n];
        apply(v, &mut ax);
        let mut r: Vec<Vec2> = rhs.iter().zip(&ax).map(|(b, a)| *b - *a).collect();
        let mut p = r.clone();
        let mut rr = dot(&r, &r);
        let stop = CG_TOLERANCE * CG_TOLERANCE * dot(rhs, rhs).max(Real::MIN_POSITIVE);
        for _ in 0..(4 * n).max(10) {
            if rr <= stop {
                break;
            }
            apply(&p, &mut ax);
            let alpha = rr / dot(&p, &ax);
            for k in 0..n {
                v[k] += p[k] * alpha;
                r[k] -= ax[k] * alpha;
            }
            let next = dot(&r, &r);
            let beta = next / rr;
            rr = next;
            for k in 0..n {
                p[k] = r[k] + p[k] * beta;
            }
        }
    }

    fn build(&mut self, w: &World) {
        let Some(o) = w.object.as_deref() else {
            return;
        };
        let s = &*w.solids;
        let dx = w.prm.spacing;
        for k in s.object.clone() {
            if o.shape.sdf(s.local[k]) > -dx {
                self.particles.push(k);
                self.rest.push(s.pos[k]);
                self.mass.push(o.density * s.volume[k]);
            }
        }
        let n = self.particles.len();
        for a in 0..n {
            for b in a + 1..n {
                let d = self.rest[b] - self.rest[a];
                if d.length() < SPRING_REACH * dx {
                    self.links.push((a, b, -d.normalize()));
                }
            }
        }
        self.displacement = vec![Vec2::ZERO; n];
        self.velocity = vec![Vec2::ZERO; n];
    }
}

impl Effect for SurfaceSprings {
    fn name(&self) -> &'static str {
        "object_springs"
    }

    fn start(&mut self, w: &mut World) {
        self.build(w);
    }

    fn move_solids(&mut self, w: &mut World, dt: Real) {
        if self.particles.is_empty() {
            return;
        }
        let (k, c) = (self.spring.stiffness, self.spring.damping);
        let n = self.particles.len();
        let mut ku = vec![Vec2::ZERO; n];
        self.structure(&self.displacement, &mut ku);
        let rhs: Vec<Vec2> = (0..n)
            .map(|i| {
                let load = w.solids.force[self.particles[i]];
                self.velocity[i] * self.mass[i] + (load - ku[i] * k) * dt
            })
            .collect();
        let mut v = self.velocity.clone();
        self.solve(dt * c + dt * dt * k, &rhs, &mut v);
        let s = &mut *w.solids;
        for (i, v) in v.into_iter().enumerate() {
            let a = (v - self.velocity[i]) / dt;
            self.velocity[i] = v;
            self.displacement[i] += v * dt;
            let p = self.particles[i];
            s.pos[p] = self.rest[i] + self.displacement[i];
            s.vel[p] = v;
            s.acc[p] = a;
            self.max_displacement = self.max_displacement.max(self.displacement[i].length());
        }
    }

    fn report(&self, r: &mut SimResult) {
        let d = r.deformation.get_or_insert_with(Deformation::default);
        d.object_max_m = Some(self.max_displacement);
        d.max_m = d.max_m.max(self.max_displacement);
    }
}

/// One finger's distal spring state: deflection (rad), its rate and acceleration.
#[derive(Debug, Clone, Copy, Default)]
struct Deflection {
    phi: Real,
    omega: Real,
    alpha: Real,
}

pub struct FlexibleFingers {
    hand: Hand,
    stiffness: Real,
    damping: Real,
    inertia: Real,
    distal_length: Real,
    fingers: [Deflection; 2],
    max_deflection: Real,
}

const DISTALS: [usize; 2] = [LEFT_DISTAL, RIGHT_DISTAL];

impl FlexibleFingers {
    /// Torsion springs from the tip stiffness `k` and damping `c`; the link is water-dense.
    pub fn new(hand: &Hand, spring: Compliance, density: Real) -> Self {
        let l = hand.links[1];
        let (_, c, h) = hand.bars()[LEFT_DISTAL];
        let area = 4.0 * h.x * h.y;
        let inertia = density * area * ((h.x * h.x + h.y * h.y) / 3.0 + c.length_squared());
        Self {
            hand: hand.clone(),
            stiffness: spring.stiffness * l * l,
            damping: spring.damping * l * l,
            inertia,
            distal_length: l,
            fingers: [Deflection::default(); 2],
            max_deflection: 0.0,
        }
    }
}

impl Effect for FlexibleFingers {
    fn name(&self) -> &'static str {
        "finger_springs"
    }

    fn move_solids(&mut self, w: &mut World, dt: Real) {
        let joints = self.hand.links_at(w.time - dt);
        let s = &*w.solids;
        let mut moments = [0.0; 2];
        for p in s.hand.clone() {
            let link = s.link[p] as usize;
            if let Some(f) = DISTALS.iter().position(|d| *d == link) {
                moments[f] += cross(s.pos[p] - joints[link].origin, s.force[p]);
            }
        }
        let (k, c, i) = (self.stiffness, self.damping, self.inertia);
        for (d, m) in self.fingers.iter_mut().zip(moments) {
            let omega = (i * d.omega + dt * (m - k * d.phi)) / (i + dt * c + dt * dt * k);
            d.alpha = (omega - d.omega) / dt;
            d.omega = omega;
            d.phi += dt * omega;
            self.max_deflection = self.max_deflection.max(d.phi.abs());
        }
    }

    fn adjust_links(&self, links: &mut [LinkState; LINK_COUNT]) {
        for (d, link) in self.fingers.iter().zip(DISTALS) {
            let l = &mut links[link];
            l.angle += d.phi;
            l.omega += d.omega;
            l.alpha += d.alpha;
        }
    }

    fn report(&self, r: &mut SimResult) {
        let tip = self.max_deflection * self.distal_length;
        let d = r.deformation.get_or_insert_with(Deformation::default);
        d.fingertip_max_m = Some(tip);
        d.fingertip_max_deg = Some(self.max_deflection.to_degrees());
        d.max_m = d.max_m.max(tip);
    }
}
