//! The loads on the object from the grid's flow, two ways.
//!
//! **Immersed-boundary forcing (the totals of record).** The blend's velocity change on the
//! faces the object owns, times `rho dA / dt`, is the force the object exerts on the water
//! (BDIM's momentum exchange, as the pair reactions are SPH's); its negative is the fluid's load
//! on the object, pressure and viscous traction together. It is the discrete momentum balance
//! itself: it needs no surface, no normal and no pressure interpolation. It is the record of a
//! fixed object's force and moment because it is the estimate that depends least on where the
//! outline falls between grid points. A free object is still moved by (and reports) the surface
//! integral: the forcing misreads an accelerating body. Until 0.4.7 it weighed the water held
//! inside the body by `1 - w`, which follows the band's stiffness and so the step (a light free
//! circle under a body force: 0.0799 m/s at 5 mm after 0.1 s, under the confined ideal's
//! 0.0845-0.0876, where the surface integral gives 0.0826; the accelerated circle's force moved
//! by 4.9% from 4 to 1 ms steps at 1 cm). It now weighs it by the fluid fraction, `1 - mu0`,
//! which does not depend on the step (0.1% over the same steps), and still reads high: the
//! accelerated circle's added mass is 1.19 of the confined ideal at 5 mm by the forcing, 1.09
//! by the surface integral and by the pressure's volume integral ([`pressure_on_faces`]), the
//! sphere's 1.14 by the latter. Measured on a dataset approach scene at
//! 5 mm cells, the scene shifted by 0, 1/4, 1/2 and 3/4 of a cell along the diagonal: mean
//! moment -0.180, -0.184, -0.190, -0.186 N m/m from the forcing against -0.163, -0.245, -0.205,
//! -0.162 from the surface integral; the forcing's ladder from 7 to 1.8 mm stays within 2.4% of
//! -0.184 where the surface integral's, 7 to 1.25 mm, spans 25%.
//!
//! **Surface integral (the cells' shares, and the cross-check, thesis eqs. 4.7-4.8).** Each
//! surface cell carries `F_c = int_c (-p n + tau n) ds` with `tau = rho nu (grad u + grad u^T)`,
//! and `M = sum_c r x F_c`. The outline integral is taken as a volume integral over the cells
//! near the surface against BDIM's smoothed surface delta, `ds -> delta(d) dA`, which is the
//! same smoothing the immersed boundary applies to the flow; each grid cell's share goes to the
//! surface cell of its closest outline point, with its moment arm from that point. The wall
//! shear is taken from two probes just outside the band (one and two cells beyond it), fitting
//! `u_t = a s + b s^2` with no slip at the surface: inside the band the velocity is the blended
//! one and its gradient there would be half the wall's. The forcing cannot be split by surface
//! cell this way: inside the body it carries the pressure's gradient, whose share near each cell
//! is not that cell's `-p n`; so `cell_moments` and `cell_forces` are the surface integral's,
//! and on the grid they sum to the cross-check, not to the totals of record.

use super::field::Layout;
use super::field::{for_each_index, unsigned};
use super::flow::{Flow, Flow3, GridFlow};
use super::immersed::{surface_delta, Owner};
use crate::measure::Loads;
use crate::scene::Object;
use crate::units::{cross, Real, Vec2, Vec3};

/// A grid cell within the smoothing half-width of the object's outline.
#[derive(Debug, Clone, Copy)]
struct BandCell {
    i: usize,
    j: usize,
    /// `delta(d) dA` (m).
    weight: Real,
    /// Outward unit normal.
    normal: Vec2,
    /// The closest outline point minus the centre of gravity (m).
    arm: Vec2,
    cell: usize,
}

/// The object's surface as the grid sees it.
#[derive(Debug, Clone)]
pub struct ObjectSurface {
    band: Vec<BandCell>,
    cells: usize,
    cog: Vec2,
    eps: Real,
}

impl ObjectSurface {
    /// The band of grid cells within `eps` of the outline of `object` where it is now.
    pub fn new(l: &Layout, object: &Object, eps: Real) -> ObjectSurface {
        let cog = object.center_of_gravity();
        let h = 1e-6 * object.shape.area().sqrt();
        let mut band = Vec::new();
        for j in 0..l.ny() {
            for i in 0..l.nx() {
                let x = l.cell_centre(i, j);
                let d = object.sdf(x);
                if d.abs() >= eps {
                    continue;
                }
                let grad = Vec2::new(
                    object.sdf(x + Vec2::X * h) - object.sdf(x - Vec2::X * h),
                    object.sdf(x + Vec2::Y * h) - object.sdf(x - Vec2::Y * h),
                );
                let normal = grad.normalize_or_zero();
                let on_surface = x - normal * d;
                let weight = surface_delta(d, eps) * l.cell_area();
                // A point on the border of two surface cells (the grid centres a cell on the
                // object, so on a symmetric outline some fall there) is shared between them
                // evenly, so that mirror images get mirrored cells.
                let along = crate::units::perp(normal) * h;
                let sides = [on_surface + along, on_surface - along]
                    .map(|p| object.shape.surface_cell(object.to_local(p)));
                let shares: &[(usize, Real)] = if sides[0] == sides[1] {
                    &[(sides[0], 1.0)]
                } else {
                    &[(sides[0], 0.5), (sides[1], 0.5)]
                };
                for &(cell, share) in shares {
                    band.push(BandCell {
                        i,
                        j,
                        weight: share * weight,
                        normal,
                        arm: on_surface - cog,
                        cell,
                    });
                }
            }
        }
        ObjectSurface {
            band,
            cells: object.shape.cell_count(),
            cog,
            eps,
        }
    }

    /// Pressure and viscous traction integrated over the outline, per surface cell.
    pub fn surface_loads(&self, flow: &Flow) -> Loads {
        let l = flow.layout;
        let mu_visc = flow.rho * flow.nu;
        let mut loads = Loads::empty(self.cells);
        let h = l.dx().max(l.dy());
        let (d1, d2) = (self.eps + h, self.eps + 2.0 * h);
        // The outline integral of a constant pressure is zero, but the band's quadrature of it
        // is not (measured on a tilted dataset square: 1 Pa everywhere gave 5e-5 to 9e-4 N m/m of
        // moment at 10 to 2.5 mm cells), and the projection fixes the pressure only up to a
        // constant that drifts with the hand's motion: the band's mean pressure is taken off
        // first. On dataset scenes that removed outliers of 30-40% from the ladder (a
        // preshape sample at 3.5 mm: 0.069 -> 0.105 N m/m beside 0.112 and 0.117 at 5 and
        // 2.5 mm; an approach sample at 7 mm: -0.287 -> -0.215).
        let (sw, sp) = self.band.iter().fold((0.0, 0.0), |(sw, sp), b| {
            (sw + b.weight, sp + b.weight * flow.pressure[b.j * l.nx() + b.i])
        });
        let gauge = if sw > 0.0 { sp / sw } else { 0.0 };
        for b in &self.band {
            let xs = self.cog + b.arm;
            let p = flow.pressure[b.j * l.nx() + b.i] - gauge;
            let mut f = -b.normal * p;
            if mu_visc > 0.0 {
                // Wall shear from two probes off the smoothed band, fitting
                // u_t(s) = a s + b s^2 (no slip at the surface): du_t/dn = a.
                let tangential = |x: Vec2| {
                    let u = flow.vel.sample(&l, x);
                    u - b.normal * u.dot(b.normal)
                };
                let (u1, u2) = (
                    tangential(xs + b.normal * d1),
                    tangential(xs + b.normal * d2),
                );
                let dudn = (u1 * (d2 * d2) - u2 * (d1 * d1)) / (d1 * d2 * (d2 - d1));
                f += dudn * mu_visc;
            }
            loads.add(b.cell, b.arm, f * b.weight);
        }
        loads.close()
    }
}

/// The fluid's force on the solid `owner` over the last step from the immersed-boundary
/// forcing, face by face, in any dimension: `visit(x, c, f)` for each face it owns where the
/// blend acts (`w < 1`), at `x`, with `f` the force along axis `c` (a face of component `c`
/// carries that component alone). The force on the solid is `-rho dV forcing / dt`; the grid
/// keeps water inside a solid, moving with it, and the forcing that gives that water the
/// acceleration `interior(x)` is not load: `rho (1 - mu0) interior(x) dV` is added back on each
/// face, `mu0` its fluid fraction.
pub fn forcing_on_faces<const D: usize>(
    flow: &GridFlow<D>,
    owner: Owner,
    dt: Real,
    interior: impl Fn([Real; D]) -> [Real; D],
    mut visit: impl FnMut([Real; D], usize, Real),
) {
    let l = flow.layout;
    let volume = l.cell_volume();
    let scale = -flow.rho * volume / dt;
    let (s, w) = (&flow.solids, &flow.weight);
    for c in 0..D {
        let mut k = 0;
        for_each_index([0; D], l.faces(c).map(|n| n as isize), |p| {
            let m = w.c[c].get(p);
            if s.owner[c][k] == owner && m < 1.0 {
                let x = l.face(c, unsigned(p));
                let held = flow.rho * (1.0 - s.mu.c[c].get(p)) * interior(x)[c] * volume;
                visit(x, c, scale * flow.forcing.c[c].get(p) + held);
            }
            k += 1;
        });
    }
}

/// The fluid's force and moment (about `cog`) on the solid `owner` over the last step, from the
/// immersed-boundary forcing ([`forcing_on_faces`]) in 2D.
pub fn forcing_load(
    flow: &Flow,
    owner: Owner,
    cog: Vec2,
    dt: Real,
    interior: impl Fn(Vec2) -> Vec2,
) -> (Vec2, Real) {
    let mut total = (Vec2::ZERO, 0.0);
    let interior = |x: [Real; 2]| interior(Vec2::from_array(x)).to_array();
    forcing_on_faces(flow, owner, dt, interior, |x, c, f| {
        let mut force = [0.0; 2];
        force[c] = f;
        let (x, f) = (Vec2::from_array(x), Vec2::from_array(force));
        total.0 += f;
        total.1 += cross(x - cog, f);
    });
    total
}

/// The fluid's force and moment vectors (about `cog`) on the solid `owner` over the last step,
/// from the immersed-boundary forcing ([`forcing_on_faces`]) in 3D.
pub fn forcing_load_3d(
    flow: &Flow3,
    owner: Owner,
    cog: Vec3,
    dt: Real,
    interior: impl Fn(Vec3) -> Vec3,
) -> (Vec3, Vec3) {
    let mut total = (Vec3::ZERO, Vec3::ZERO);
    let interior = |x: [Real; 3]| interior(Vec3::from_array(x)).to_array();
    forcing_on_faces(flow, owner, dt, interior, |x, c, f| {
        let mut force = [0.0; 3];
        force[c] = f;
        let (x, f) = (Vec3::from_array(x), Vec3::from_array(force));
        total.0 += f;
        total.1 += (x - cog).cross(f);
    });
    total
}

/// The cross-check of the load on the object, `(force, moment about the centre of gravity)`:
/// the forcing on its faces, with the water inside it accelerating as the body does (`rigid`,
/// a free object's `(acceleration of the centre of gravity, angular acceleration, angular
/// velocity)`) and held against the fluid's body force `g`.
pub fn object_forcing_load(
    flow: &Flow,
    object: &Object,
    dt: Real,
    rigid: Option<(Vec2, Real, Real)>,
) -> (Vec2, Real) {
    let cog = object.center_of_gravity();
    let (a, alpha, omega) = rigid.unwrap_or((Vec2::ZERO, 0.0, 0.0));
    let g = Vec2::from_array(flow.body_force);
    forcing_load(flow, Owner::Object, cog, dt, |x| {
        let r = x - cog;
        a + crate::units::perp(r) * alpha - r * (omega * omega) - g
    })
}

/// The pressure's moment on the object about its centre of gravity, as a volume integral over
/// its smoothed inside: `M = -int chi (r x grad p) dA`, with `chi = 1 - mu0` on the faces the
/// object owns and `grad p` the step's pressure differenced onto the faces. Summed by parts
/// this is `-oint p (r x n) ds` over BDIM's smoothed surface, so it is the pressure alone, with
/// no traction: on a circle `r x n = 0` and it gives no moment.
pub fn pressure_volume_moment(flow: &Flow, object: &Object) -> Real {
    let cog = object.center_of_gravity();
    let mut moment = 0.0;
    pressure_on_faces(flow, Owner::Object, |x, c, f| {
        let mut force = [0.0; 2];
        force[c] = f;
        moment += cross(Vec2::from_array(x) - cog, Vec2::from_array(force));
    });
    moment
}

/// The pressure's force on the solid `owner` as a volume integral over its smoothed inside, face
/// by face in any dimension: `visit(x, c, f)` with `f = -chi dp/dx_c dV` on each interior face
/// it owns, `chi = 1 - mu0`, and `dp/dx_c` the step's pressure differenced onto the face. Summed
/// by parts it is `-oint p n ds` over BDIM's smoothed surface.
pub fn pressure_on_faces<const D: usize>(
    flow: &GridFlow<D>,
    owner: Owner,
    mut visit: impl FnMut([Real; D], usize, Real),
) {
    let l = flow.layout;
    let volume = l.cell_volume();
    let s = &flow.solids;
    for c in 0..D {
        let faces = l.faces(c);
        let mut lo = [0; D];
        lo[c] = 1;
        for_each_index(lo, l.n.map(|n| n as isize), |p| {
            let q = unsigned(p);
            let (mut k, mut stride) = (0, 1);
            for a in 0..D {
                k += q[a] * stride;
                stride *= faces[a];
            }
            if s.owner[c][k] == owner {
                let mut below = q;
                below[c] -= 1;
                let chi = 1.0 - s.mu.c[c].get(p);
                let dp = flow.pressure[l.cell_index(q)] - flow.pressure[l.cell_index(below)];
                visit(l.face(c, q), c, -chi * dp / l.h[c] * volume);
            }
        });
    }
}
