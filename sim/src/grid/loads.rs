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
//! The other way, the surface integral of pressure and traction (the cells' shares, and the
//! cross-check), is [`super::surface`].

use super::field::{for_each_index, unsigned};
use super::flow::{Flow, Flow3, GridFlow};
use super::immersed::Owner;
use crate::scene::Object;
use crate::units::{cross, Real, Vec2, Vec3};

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
