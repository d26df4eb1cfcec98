//! The surface integral of pressure and viscous traction over the object (the cells' shares,
//! and the cross-check of the forcing; thesis eqs. 4.7-4.8), in any dimension.
//!
//! Each surface cell carries `F_c = int_c (-p n + tau n) ds` with
//! `tau = rho nu (grad u + grad u^T)`, and `M = sum_c r x F_c`. The outline integral is taken as a volume integral over the cells
//! near the surface against BDIM's smoothed surface delta, `ds -> delta(d) dA`, which is the
//! same smoothing the immersed boundary applies to the flow; each grid cell's share goes to the
//! surface cell of its closest outline point, with its moment arm from that point. The wall
//! shear is taken from two probes just outside the band (one and two cells beyond it), fitting
//! `u_t = a s + b s^2` with no slip at the surface: inside the band the velocity is the blended
//! one and its gradient there would be half the wall's. The forcing cannot be split by surface
//! cell this way: inside the body it carries the pressure's gradient, whose share near each cell
//! is not that cell's `-p n`; so `cell_moments` and `cell_forces` are the surface integral's,
//! and on the grid they sum to the cross-check, not to the totals of record.
//!
//! One code for both dimensions ([`ObjectSurface`] over `D`, bodies through [`SurfaceBody`]).
//! The 2D grid samples the band at its cells ([`Quadrature::AtCells`], its results unchanged to
//! the bit since 0.3); the 3D grid samples the exact surface ([`Quadrature::AtSurface`]), which
//! the box-shaped 3D object needs (its docs say why, with the numbers).

mod bodies;

use super::field::Layout;
use super::field::{for_each_index, sample_cells, unsigned};
use super::flow::{Flow, Flow3, GridFlow};
use super::immersed::surface_delta;
use crate::measure::{Loads, Loads3d};
use crate::units::{Real, Vec2, Vec3};

/// How far from 1 the length of the distance's gradient may be before a point counts as one
/// where the nearest surface point is not unique.
const KINK: Real = 1e-6;
/// How far below zero, relative to the largest, a fitted weight's factor may round.
const FIT_ROUNDING: Real = 1e-9;
/// The quadrature patches' width at the surface, in grid cells.
const PATCH_CELLS: Real = 2.0;

/// What the surface integral needs of a body, in any dimension.
pub trait SurfaceBody<const D: usize> {
    /// Signed distance from the tank point `x` to the surface (m, negative inside).
    fn distance(&self, x: [Real; D]) -> Real;
    /// The surface cell of the tank point `x` on the surface.
    fn surface_cell(&self, x: [Real; D]) -> usize;
    /// How many surface cells there are.
    fn surface_cells(&self) -> usize;
    fn centre_of_gravity(&self) -> [Real; D];
    /// A length on the body's scale (m), for the normals' finite differences.
    fn size(&self) -> Real;
    /// For the quadrature at the surface ([`Quadrature::AtSurface`]): the patch of the surface
    /// that the surface point `x` lies in, patches about `width` across and each within one
    /// surface cell, as `(an id, its exact area (m^(D-1)))`; `None` keeps the band's own
    /// weights.
    fn patch(&self, _x: [Real; D], _width: Real) -> Option<Patch<D>> {
        None
    }
    /// The exact outward normal at the surface point `x`, for the quadrature at the surface;
    /// `None` takes the distance's gradient.
    fn normal_at(&self, _x: [Real; D]) -> Option<[Real; D]> {
        None
    }
}

/// A piece of the surface that the quadrature at the surface makes exact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch<const D: usize> {
    /// Unique among the body's patches.
    pub id: usize,
    /// Its exact area (m^(D-1)).
    pub area: Real,
    /// A flat patch's centroid and in-plane unit axes (the first `D - 1` of `axes`): the band's
    /// weights are then fitted to its first moments as well as its area.
    pub flat: Option<([Real; D], [[Real; D]; 2])>,
}

/// How the band's quadrature samples the surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quadrature {
    /// Each band cell's own pressure, with the weights the smoothed delta gives (the 2D grid's
    /// since 0.3).
    AtCells,
    /// The band sampling the body's exact surface (3D, since 0.4.9): each band cell's share
    /// takes the pressure interpolated to its closest surface point and the surface's exact
    /// normal there, and the band's weights are fitted on patches about two cells across
    /// ([`SurfaceBody::patch`]) to each patch's exact area and first moments. The delta sampled
    /// at cell centres with the distance's gradient as normal ([`Quadrature::AtCells`]) puts a
    /// face's pressure a tenth of a cell off the face on average, and on a box aligned with the
    /// grid and centred on a cell, as the 3D scenes place their cube, quantises each face's
    /// extent to whole cells and gives the cells on its diagonals the mean of two faces'
    /// normals at full weight: 0.5-8.2% error in Archimedes' force at 2-5 mm cells, where this
    /// quadrature gives under 0.2% (the test below).
    AtSurface,
}

/// `a . b`, summed from the first axis (glam's order).
fn dot<const D: usize>(a: [Real; D], b: [Real; D]) -> Real {
    let mut s = a[0] * b[0];
    for d in 1..D {
        s += a[d] * b[d];
    }
    s
}

/// `a + s b`.
fn along<const D: usize>(a: [Real; D], b: [Real; D], s: Real) -> [Real; D] {
    let mut out = a;
    for d in 0..D {
        out[d] = a[d] + b[d] * s;
    }
    out
}

/// `v / |v|`, or zero when that is not finite (glam's `normalize_or_zero`).
fn unit_or_zero<const D: usize>(v: [Real; D]) -> [Real; D] {
    let rcp = 1.0 / dot(v, v).sqrt();
    if rcp.is_finite() && rcp > 0.0 {
        v.map(|x| x * rcp)
    } else {
        [0.0; D]
    }
}

/// Unit tangents to a surface of unit normal `n`: `perp(n)` in 2D; in 3D `t1 = n x e_k`
/// normalised, with `e_k` the axis `n` leans on least (the first at a tie), and `t2 = n x t1`,
/// so that a face normal to an axis gets tangents along the other two.
fn tangents<const D: usize>(n: [Real; D]) -> Vec<[Real; D]> {
    match D {
        2 => {
            let mut t = [0.0; D];
            (t[0], t[1]) = (-n[1], n[0]);
            vec![t]
        }
        3 => {
            let n3 = Vec3::new(n[0], n[1], n[2]);
            let k = (1..3).fold(0, |k, a| if n[a].abs() < n[k].abs() { a } else { k });
            let t1 = n3.cross(Vec3::AXES[k]).normalize_or_zero();
            let t2 = n3.cross(t1);
            [t1, t2]
                .iter()
                .map(|t| {
                    let mut out = [0.0; D];
                    out.copy_from_slice(&t.to_array()[..D]);
                    out
                })
                .collect()
        }
        _ => Vec::new(),
    }
}

/// A grid cell within the smoothing half-width of the object's surface, with the share of it
/// that one surface cell takes.
#[derive(Debug, Clone, Copy)]
struct BandCell<const D: usize> {
    /// The grid cell (its row-major index among the cells).
    index: usize,
    /// `delta(d) dV` (m^(D-1)) times the surface cell's share.
    weight: Real,
    /// Outward unit normal.
    normal: [Real; D],
    /// The closest surface point minus the centre of gravity (m).
    arm: [Real; D],
    cell: usize,
    /// The quadrature patch, at the surface.
    patch: Option<Patch<D>>,
}

/// The part of a band cell that one surface cell (and, at the surface, one patch) takes.
struct Share<const D: usize> {
    cell: usize,
    share: Real,
    normal: [Real; D],
    patch: Option<Patch<D>>,
}

/// How the band cell whose closest surface point is `on_surface` is shared. A point on the
/// border of surface cells (the grid centres a cell on the object, so on a symmetric surface
/// some fall there) is shared between them evenly, so that mirror images get mirrored cells:
/// the cells of the points a step `h` away along every combination of the tangents' senses,
/// each taking its share, and at the surface the exact normal and the patch there.
fn shares_at<const D: usize>(
    body: &impl SurfaceBody<D>,
    on_surface: [Real; D],
    gradient_normal: [Real; D],
    h: Real,
    quadrature: Quadrature,
    width: Real,
) -> Vec<Share<D>> {
    let mut points = vec![on_surface];
    for t in tangents(gradient_normal) {
        points = points
            .iter()
            .flat_map(|&x| [along(x, t, h), along(x, t, -h)])
            .collect();
    }
    let each = 1.0 / points.len() as Real;
    let mut shares: Vec<Share<D>> = Vec::new();
    for x in points {
        let cell = body.surface_cell(x);
        let (normal, patch) = match quadrature {
            Quadrature::AtCells => (gradient_normal, None),
            Quadrature::AtSurface => (
                body.normal_at(x).unwrap_or(gradient_normal),
                body.patch(x, width),
            ),
        };
        let same = |s: &&mut Share<D>| s.cell == cell && s.patch.map(|p| p.id) == patch.map(|p| p.id);
        match shares.iter_mut().find(same) {
            Some(s) => s.share += each,
            None => shares.push(Share {
                cell,
                share: each,
                normal,
                patch,
            }),
        }
    }
    shares
}

/// The object's surface as the grid sees it, in any dimension.
#[derive(Debug, Clone)]
pub struct ObjectSurface<const D: usize = 2> {
    band: Vec<BandCell<D>>,
    cells: usize,
    cog: [Real; D],
    eps: Real,
    quadrature: Quadrature,
}

impl<const D: usize> ObjectSurface<D> {
    /// The band of grid cells within `eps` of the surface of `body` where it is now.
    pub fn new(
        l: &Layout<D>,
        body: &impl SurfaceBody<D>,
        eps: Real,
        quadrature: Quadrature,
    ) -> ObjectSurface<D> {
        let cog = body.centre_of_gravity();
        let h = 1e-6 * body.size();
        let mut band = Vec::new();
        for_each_index([0; D], l.n.map(|n| n as isize), |p| {
            let q = unsigned(p);
            let x = l.centre(q);
            let d = body.distance(x);
            if d.abs() >= eps {
                return;
            }
            let mut grad = [0.0; D];
            for a in 0..D {
                let (mut up, mut down) = (x, x);
                up[a] += h;
                down[a] -= h;
                grad[a] = body.distance(up) - body.distance(down);
            }
            let gradient_normal = unit_or_zero(grad);
            let on_surface = along(x, gradient_normal, -d);
            let mut weight = surface_delta(d, eps) * l.cell_volume();
            if quadrature == Quadrature::AtSurface {
                // `ds -> delta(d) |grad d| dV`: `|grad d|` is 1 but where the nearest surface
                // point is not unique (a box's inside diagonals, which a grid centred on a box
                // meets exactly): there the difference is the mean of the faces' normals, and
                // its length the share each face takes.
                let stretch = dot(grad, grad).sqrt() / (2.0 * h);
                if (stretch - 1.0).abs() > KINK {
                    weight *= stretch;
                }
            }
            let width = PATCH_CELLS * l.h.iter().fold(0.0, |m: Real, h| m.max(*h));
            let shares = shares_at(body, on_surface, gradient_normal, h, quadrature, width);
            let mut arm = on_surface;
            for a in 0..D {
                arm[a] = on_surface[a] - cog[a];
            }
            for share in shares {
                band.push(BandCell {
                    index: l.cell_index(q),
                    weight: share.share * weight,
                    normal: share.normal,
                    arm,
                    cell: share.cell,
                    patch: share.patch,
                });
            }
        });
        let cells = body.surface_cells();
        fit_to_patches(&mut band, &cog);
        ObjectSurface {
            band,
            cells,
            cog,
            eps,
            quadrature,
        }
    }

    /// How many surface cells the loads are split into.
    pub fn cells(&self) -> usize {
        self.cells
    }

    /// Pressure and viscous traction integrated over the surface: `visit(cell, arm, f)` with
    /// each band cell's share `f` of surface cell `cell`'s force, at `arm` from the centre of
    /// gravity.
    pub fn tractions(&self, flow: &GridFlow<D>, mut visit: impl FnMut(usize, [Real; D], [Real; D])) {
        let l = flow.layout;
        let mu_visc = flow.rho * flow.nu;
        let h = l.h.iter().fold(l.h[0], |m, h| m.max(*h));
        let (d1, d2) = (self.eps + h, self.eps + 2.0 * h);
        // The surface integral of a constant pressure is zero, but the band's quadrature of it
        // is not (measured on a tilted dataset square: 1 Pa everywhere gave 5e-5 to 9e-4 N m/m
        // of moment at 10 to 2.5 mm cells), and the projection fixes the pressure only up to a
        // constant that drifts with the hand's motion: the band's mean pressure is taken off
        // first. On 2D dataset scenes that removed outliers of 30-40% from the ladder (a
        // preshape sample at 3.5 mm: 0.069 -> 0.105 N m/m beside 0.112 and 0.117 at 5 and
        // 2.5 mm; an approach sample at 7 mm: -0.287 -> -0.215).
        let (sw, sp) = self.band.iter().fold((0.0, 0.0), |(sw, sp), b| {
            (sw + b.weight, sp + b.weight * flow.pressure[b.index])
        });
        let gauge = if sw > 0.0 { sp / sw } else { 0.0 };
        for b in &self.band {
            let mut xs = self.cog;
            for a in 0..D {
                xs[a] = self.cog[a] + b.arm[a];
            }
            let p = match self.quadrature {
                Quadrature::AtCells => flow.pressure[b.index],
                Quadrature::AtSurface => sample_cells(&l, &flow.pressure, xs),
            } - gauge;
            let mut f = b.normal.map(|n| -n * p);
            if mu_visc > 0.0 {
                // Wall shear from two probes off the smoothed band, fitting
                // u_t(s) = a s + b s^2 (no slip at the surface): du_t/dn = a.
                let tangential = |x: [Real; D]| {
                    let u = flow.vel.sample_at(&l, x);
                    along(u, b.normal, -dot(u, b.normal))
                };
                let (u1, u2) = (
                    tangential(along(xs, b.normal, d1)),
                    tangential(along(xs, b.normal, d2)),
                );
                for a in 0..D {
                    let dudn = (u1[a] * (d2 * d2) - u2[a] * (d1 * d1)) / (d1 * d2 * (d2 - d1));
                    f[a] += dudn * mu_visc;
                }
            }
            visit(b.cell, b.arm, f.map(|f| f * b.weight));
        }
    }
}

/// At the surface, each patch's band weights are scaled to sum to its exact area, and on a
/// flat patch fitted, `w_i -> w_i (c_0 + c . s_i)` with `s_i` a sample's coordinates along the
/// patch's axes from its centroid, to its first moments too (`sum w_i s_i = 0`): the band's
/// samples project onto a box's edges from outside, which moves a patch's centroid. A fit that
/// would make a weight negative, or a system that is singular, keeps the scaling alone.
fn fit_to_patches<const D: usize>(band: &mut [BandCell<D>], cog: &[Real; D]) {
    let mut members: std::collections::HashMap<usize, Vec<usize>> = Default::default();
    for (k, b) in band.iter().enumerate() {
        if let Some(p) = b.patch {
            members.entry(p.id).or_default().push(k);
        }
    }
    for ks in members.values() {
        let Some(patch) = band[ks[0]].patch else { continue };
        let sum: Real = ks.iter().map(|&k| band[k].weight).sum();
        if sum <= 0.0 {
            continue;
        }
        let scale = patch.area / sum;
        let fitted = patch.flat.and_then(|(centre, axes)| {
            let m = D; // unknowns: c_0 and D - 1 slopes
            let coords = |k: usize| {
                let mut s = [0.0; 3];
                s[0] = 1.0;
                for (j, axis) in axes.iter().take(D - 1).enumerate() {
                    let mut x = [0.0; D];
                    for a in 0..D {
                        x[a] = cog[a] + band[k].arm[a] - centre[a];
                    }
                    s[j + 1] = dot(x, *axis);
                }
                s
            };
            let mut a = [[0.0; 4]; 3];
            for &k in ks {
                let s = coords(k);
                for r in 0..m {
                    for c in 0..m {
                        a[r][c] += band[k].weight * s[r] * s[c];
                    }
                }
            }
            a[0][m] = patch.area;
            let c = solve_small(a, m)?;
            let factors: Vec<Real> = ks
                .iter()
                .map(|&k| {
                    let s = coords(k);
                    (0..m).map(|j| c[j] * s[j]).sum::<Real>()
                })
                .collect();
            // A factor that is zero but for rounding (a sample on a patch's border that the
            // fit leaves out) is zero: which side of zero it lands on must not decide between
            // fitting and scaling, or mirror-image patches get different weights.
            let largest = factors.iter().fold(0.0, |m: Real, f| m.max(f.abs()));
            let floor = -FIT_ROUNDING * largest;
            factors
                .iter()
                .all(|f| *f >= floor)
                .then(|| factors.iter().map(|f| f.max(0.0)).collect::<Vec<Real>>())
        });
        for (i, &k) in ks.iter().enumerate() {
            band[k].weight *= fitted.as_ref().map_or(scale, |f| f[i]);
        }
    }
}

/// Solves the `m x m` system in the augmented rows of `a` (column `m` the right side) by
/// Gaussian elimination with partial pivoting; `None` when it is singular.
fn solve_small(mut a: [[Real; 4]; 3], m: usize) -> Option<[Real; 3]> {
    let scale = (0..m).map(|r| a[r][r].abs()).fold(0.0, Real::max);
    for col in 0..m {
        let pivot = (col..m).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, pivot);
        for r in 0..m {
            if r != col {
                let f = a[r][col] / a[col][col];
                for c in col..=m {
                    a[r][c] -= f * a[col][c];
                }
            }
        }
    }
    let mut x = [0.0; 3];
    for r in 0..m {
        x[r] = a[r][m] / a[r][r];
    }
    Some(x)
}

impl ObjectSurface<2> {
    /// Pressure and viscous traction integrated over the outline, per surface cell.
    pub fn surface_loads(&self, flow: &Flow) -> Loads {
        let mut loads = Loads::empty(self.cells);
        self.tractions(flow, |cell, arm, f| {
            loads.add(cell, Vec2::from_array(arm), Vec2::from_array(f))
        });
        loads.close()
    }
}

impl ObjectSurface<3> {
    /// Pressure and viscous traction integrated over the surface, per surface cell, with the
    /// moments about the centre of gravity.
    pub fn surface_loads(&self, flow: &Flow3) -> Loads3d {
        let mut loads = Loads3d::empty(self.cells);
        self.tractions(flow, |cell, arm, f| {
            loads.add(cell, Vec3::from_array(arm), Vec3::from_array(f))
        });
        loads.close()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::field::Boundaries;
    use crate::scene::spec3d::Motion3d;
    use crate::scene::Object3d;
    use crate::shape3d::{Pose3d, Shape3d};
    use crate::units::{rotation_rpy, Mat3};

    /// A held box of half extents `half` at `pose`, its faces split 3 x 3.
    fn held_box(half: Vec3, pose: Pose3d) -> Object3d {
        Object3d {
            shape: Shape3d::Box { half },
            pose,
            motion: Motion3d::Fixed,
            density: 1000.0,
            cells_per_edge: 3,
        }
    }

    /// The surface integral of a pressure field over a box in still water, at cell `h`:
    /// `(force, moment about the centre)`, and the surface cells' forces.
    fn box_loads(h: Real, body: &Object3d, pressure: impl Fn(Vec3) -> Real) -> Loads3d {
        let layout = Layout::<3>::over([0.2, 0.16, 0.18], h).centred_on_point(body.pose.origin.to_array());
        let mut flow = Flow3::new(layout, Boundaries::closed(), 1e-6, 1000.0);
        for k in 0..layout.n[2] {
            for j in 0..layout.n[1] {
                for i in 0..layout.n[0] {
                    let x = Vec3::from_array(layout.centre([i, j, k]));
                    flow.pressure[layout.cell_index([i, j, k])] = pressure(x);
                }
            }
        }
        let surface = ObjectSurface::<3>::new(&layout, body, layout.h[0], Quadrature::AtSurface);
        assert_eq!(surface.cells(), 54);
        surface.surface_loads(&flow)
    }

    /// The surface integral in 3D against two closed forms on a box `a x b x c` (half extents)
    /// in still water, with the pressure `p = p0 + g . r + k x' y'` (`r` from the box's centre,
    /// `x', y'` along its own axes). By the divergence theorem the force is `-int grad p dV =
    /// -V g` (Archimedes: the `k` term's cancels) and the moment about the centre `-int r x grad
    /// p dV`, which in the box's frame is `(0, 0, -k V (a^2 - b^2) / 3)`, a difference of the
    /// faces' second moments; `p0` contributes nothing. Two placements at cells of 5, 4, 3.3, 2.5
    /// and 2 mm: the box tilted by (10, -20, 35) degrees, and upright on a grid centred on it (as
    /// the 3D scenes place their cube, the hardest case for the band: its cells sit exactly on
    /// the box's diagonals and project onto its edges).
    ///
    /// Measured, force error of `|V g|` and moment error of `|M|`, at the five cells: tilted
    /// 0.44, 0.22, 0.06, 0.09, 0.04% and 1.5, 1.7, 0.26, 0.29, 0.31%; upright 0.00, 0.20, 0.00,
    /// 0.00, 0.00% and 6.4, 2.4, 10.2, 3.5, 0.01%. The band's cell-centred quadrature before
    /// [`Quadrature::AtSurface`] gave 0.5-8.2% and 2.1-27% upright. Required: force within 1%
    /// everywhere, moment within 2% tilted and 12% upright.
    #[test]
    fn the_3d_surface_integral_gives_archimedes_force_and_the_closed_form_moment_on_a_box() {
        let half = Vec3::new(0.03, 0.018, 0.022);
        let (g, k, p0) = (Vec3::new(120.0, -340.0, 9810.0), 4.0e5, 2.0e4);
        let volume = 8.0 * half.x * half.y * half.z;
        let want_force = -g * volume;
        let tilted = rotation_rpy([10f64.to_radians(), -20f64.to_radians(), 35f64.to_radians()]);
        for (rotation, moment_tolerance) in [(tilted, 0.02), (Mat3::IDENTITY, 0.12)] {
            let pose = Pose3d {
                origin: Vec3::new(0.1013, 0.0787, 0.0921),
                rotation,
            };
            let body = held_box(half, pose);
            let want_moment = rotation
                * Vec3::new(0.0, 0.0, -k * volume * (half.x * half.x - half.y * half.y) / 3.0);
            let pressure = |x: Vec3| {
                let local = pose.to_local(x);
                p0 + g.dot(x - pose.origin) + k * local.x * local.y
            };
            for h in [0.005, 0.004, 0.0033, 0.0025, 0.002] {
                let loads = box_loads(h, &body, pressure);
                let summed: Vec3 = loads.cell_forces.iter().sum();
                assert!((summed - loads.force).length() <= 1e-12 * loads.force.length());
                let ef = (loads.force - want_force).length() / want_force.length();
                let em = (loads.moment - want_moment).length() / want_moment.length();
                let msg = format!(
                    "{rotation:?}, h {h}: force {:?} vs {want_force:?} ({ef:.4}), moment {:?} vs \
                     {want_moment:?} ({em:.4})",
                    loads.force, loads.moment
                );
                println!("{msg}");
                assert!(ef <= 0.01 && em <= moment_tolerance, "{msg}");
            }
        }

        // The k term alone on the untilted box: matching cells of opposite faces (mirrored
        // through the centre) carry opposite forces.
        let pose = Pose3d {
            origin: Vec3::new(0.1013, 0.0787, 0.0921),
            rotation: Mat3::IDENTITY,
        };
        let upright = held_box(half, pose);
        let loads = box_loads(0.005, &upright, |x| {
            let r = x - pose.origin;
            k * r.x * r.y
        });
        let n = 3;
        let scale = loads.cell_forces.iter().map(|f| f.length()).fold(0.0, Real::max);
        assert!(scale > 0.0);
        for face in 0..3 {
            for row in 0..n {
                for col in 0..n {
                    let lo = 2 * face * n * n + n * row + col;
                    let hi = (2 * face + 1) * n * n + n * (n - 1 - row) + (n - 1 - col);
                    let sum = loads.cell_forces[lo] + loads.cell_forces[hi];
                    assert!(sum.length() <= 1e-9 * scale, "cells {lo} and {hi}: {sum:?} of {scale}");
                }
            }
        }
    }
}
