//! The loads on the object from the grid's flow, two ways.
//!
//! **Surface integral (the load of record, thesis eqs. 4.7-4.8).** Each surface cell carries
//! `F_c = int_c (-p n + tau n) ds` with `tau = rho nu (grad u + grad u^T)`, and
//! `M = sum_c r x F_c`. The outline integral is taken as a volume integral over the cells near
//! the surface against BDIM's smoothed surface delta, `ds -> delta(d) dA`, which is the
//! same smoothing the immersed boundary applies to the flow; each grid cell's share goes to the
//! surface cell of its closest outline point, with its moment arm from that point.
//!
//! **Immersed-boundary forcing (the cross-check).** The blend's velocity change on the faces the
//! object owns, times `rho dA / dt`, is the force the object exerts on the water; its negative
//! is an independent estimate of the load that needs no surface, no normal and no pressure
//! interpolation.

use super::field::Layout;
use super::flow::Flow;
use super::immersed::{surface_delta, Owner};
use crate::measure::Loads;
use crate::scene::Object;
use crate::units::{cross, Real, Vec2};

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
}

impl ObjectSurface {
    /// The band of grid cells within `eps` of the outline of `object` where it is now.
    pub fn new(l: &Layout, object: &Object, eps: Real) -> ObjectSurface {
        let cog = object.center_of_gravity();
        let h = 1e-6 * object.shape.area().sqrt();
        let mut band = Vec::new();
        for j in 0..l.ny {
            for i in 0..l.nx {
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
                band.push(BandCell {
                    i,
                    j,
                    weight: surface_delta(d, eps) * l.cell_area(),
                    normal,
                    arm: on_surface - cog,
                    cell: object.shape.surface_cell(object.to_local(on_surface)),
                });
            }
        }
        ObjectSurface {
            band,
            cells: object.shape.cell_count(),
        }
    }

    /// Pressure and viscous traction integrated over the outline, per surface cell.
    pub fn surface_loads(&self, flow: &Flow) -> Loads {
        let l = flow.layout;
        let mu_visc = flow.rho * flow.nu;
        let mut loads = Loads::empty(self.cells);
        for b in &self.band {
            let p = flow.pressure[b.j * l.nx + b.i];
            let mut f = -b.normal * p;
            if mu_visc > 0.0 {
                f += traction(flow, b.i, b.j, b.normal) * mu_visc;
            }
            loads.add(b.cell, b.arm, f * b.weight);
        }
        loads.close()
    }

    /// The total moment of the immersed-boundary forcing on the faces `owner` owns, about
    /// `cog`, and the force: `(force, moment)` of the fluid on that solid over the last step.
    pub fn forcing_load(flow: &Flow, owner: Owner, cog: Vec2, dt: Real) -> (Vec2, Real) {
        let l = flow.layout;
        let scale = -flow.rho * l.cell_area() / dt;
        let (mut force, mut moment) = (Vec2::ZERO, 0.0);
        let s = &flow.solids;
        for j in 0..l.ny {
            for i in 0..=l.nx {
                if s.owner_u[j * (l.nx + 1) + i] == owner {
                    let f = Vec2::new(scale * flow.forcing.u.at(i as isize, j as isize), 0.0);
                    force += f;
                    moment += cross(l.u_face(i, j) - cog, f);
                }
            }
        }
        for j in 0..=l.ny {
            for i in 0..l.nx {
                if s.owner_v[j * l.nx + i] == owner {
                    let f = Vec2::new(0.0, scale * flow.forcing.v.at(i as isize, j as isize));
                    force += f;
                    moment += cross(l.v_face(i, j) - cog, f);
                }
            }
        }
        (force, moment)
    }
}

/// `(grad u + grad u^T) n` at the centre of cell `(i, j)` by central differences of the
/// cell-centred velocity (one-sided at the tank's sides).
fn traction(flow: &Flow, i: usize, j: usize, n: Vec2) -> Vec2 {
    let l = flow.layout;
    let c = |i: usize, j: usize| flow.vel.at_centre(i, j);
    let (im, ip) = (i.saturating_sub(1), (i + 1).min(l.nx - 1));
    let (jm, jp) = (j.saturating_sub(1), (j + 1).min(l.ny - 1));
    let ddx = (c(ip, j) - c(im, j)) / ((ip - im) as Real * l.dx);
    let ddy = (c(i, jp) - c(i, jm)) / ((jp - jm) as Real * l.dy);
    let (ux, vx, uy, vy) = (ddx.x, ddx.y, ddy.x, ddy.y);
    let shear = uy + vx;
    Vec2::new(2.0 * ux * n.x + shear * n.y, shear * n.x + 2.0 * vy * n.y)
}
