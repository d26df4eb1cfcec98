//! Storage of the staggered (MAC, Harlow & Welch 1965) grid in `D` dimensions: cell-centred
//! scalars and the `D` face-centred velocity components, each padded with [`GHOST`] layers that
//! the boundary conditions fill, so that every stencil reads its neighbours without a branch.
//! Written once over the dimension (issue 34), axis 0 (x) fastest in memory.
//!
//! Indexing (cell sizes `h[a]`, `n[a]` cells along axis `a`, over the box from `origin`):
//! - a scalar at index `p` sits at the cell centre `origin + (p + 1/2) h`, `p[a] < n[a]`;
//! - velocity component `c` at index `p` sits on the face `origin + (p + 1/2 - e_c / 2) h`
//!   (half a cell lower along its own axis), `p[c] <= n[c]` and `p[a] < n[a]` for `a != c`.
//!
//! In 2D that is `u(i, j)` on the vertical face at `(i dx, (j + 1/2) dy)` and `v(i, j)` on the
//! horizontal face at `((i + 1/2) dx, j dy)`; the 2D names (`nx`, `u_face`, `at(i, j)`, ...)
//! are kept as shorthands on `D = 2`.

use crate::units::{Real, Vec2};

/// Ghost layers on every side: the limited upwind stencils reach two faces away.
pub const GHOST: usize = 2;

/// `p + s e_a`.
#[inline]
pub fn shifted<const D: usize>(mut p: [isize; D], a: usize, s: isize) -> [isize; D] {
    p[a] += s;
    p
}

/// `p` as indices into the interior.
#[inline]
pub fn unsigned<const D: usize>(p: [isize; D]) -> [usize; D] {
    let mut q = [0; D];
    for a in 0..D {
        q[a] = p[a] as usize;
    }
    q
}

/// Calls `f` on every index of the box `lo[a] <= p[a] < hi[a]`, axis 0 fastest.
#[inline]
pub fn for_each_index<const D: usize>(lo: [isize; D], hi: [isize; D], mut f: impl FnMut([isize; D])) {
    if (0..D).any(|a| hi[a] <= lo[a]) {
        return;
    }
    let mut p = lo;
    loop {
        f(p);
        let mut a = 0;
        loop {
            p[a] += 1;
            if p[a] < hi[a] {
                break;
            }
            p[a] = lo[a];
            a += 1;
            if a == D {
                return;
            }
        }
    }
}

/// Calls `f(p, len)` on every row along axis 0 of the box `lo[a] <= p[a] < hi[a]`: `p` is the
/// row's first index, `len` its length.
#[inline]
pub fn for_each_row<const D: usize>(lo: [isize; D], hi: [isize; D], mut f: impl FnMut([isize; D], usize)) {
    let len = hi[0] - lo[0];
    let mut first = hi;
    first[0] = lo[0] + 1;
    if len > 0 {
        for_each_index(lo, first, |p| f(p, len as usize));
    }
}

/// The index along each axis of the `k`-th point of a box of extent `n`, axis 0 fastest.
#[inline]
pub fn unflatten<const D: usize>(mut k: usize, n: [usize; D]) -> [usize; D] {
    let mut p = [0; D];
    for a in 0..D {
        p[a] = k % n[a];
        k /= n[a];
    }
    p
}

/// A `D`-dimensional array of `n` interior values with [`GHOST`] layers around them, axis 0
/// fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct Array<const D: usize = 2> {
    /// Interior extent along each axis.
    pub n: [usize; D],
    pub data: Vec<Real>,
    /// Distance in `data` between `p` and `p + e_a`, for each axis `a`.
    strides: [usize; D],
}

impl<const D: usize> Array<D> {
    pub fn zeros_n(n: [usize; D]) -> Array<D> {
        let mut strides = [1; D];
        for a in 1..D {
            strides[a] = strides[a - 1] * (n[a - 1] + 2 * GHOST);
        }
        Array {
            n,
            data: vec![0.0; n.iter().map(|n| n + 2 * GHOST).product()],
            strides,
        }
    }

    /// Distance in `data` between `p` and `p + e_a`, for each axis `a`.
    #[inline]
    pub fn strides(&self) -> [usize; D] {
        self.strides
    }

    /// Position in `data` of index `p`; `p` may reach `GHOST` layers outside.
    #[inline(always)]
    pub fn index(&self, p: [isize; D]) -> usize {
        let g = GHOST as isize;
        let mut k = 0;
        for a in 0..D {
            k += (p[a] + g) * self.strides[a] as isize;
        }
        k as usize
    }

    #[inline(always)]
    pub fn get(&self, p: [isize; D]) -> Real {
        self.data[self.index(p)]
    }

    #[inline(always)]
    pub fn put(&mut self, p: [isize; D], value: Real) {
        let k = self.index(p);
        self.data[k] = value;
    }

    /// The values of `self` from `p` on along axis 0.
    #[inline(always)]
    pub fn from(&self, p: [isize; D]) -> &[Real] {
        &self.data[self.index(p)..]
    }

    /// The `len` values from `p` on along axis 0, to change.
    #[inline(always)]
    pub fn row_mut(&mut self, p: [isize; D], len: usize) -> &mut [Real] {
        let k = self.index(p);
        &mut self.data[k..k + len]
    }

    pub fn fill(&mut self, value: Real) {
        self.data.iter_mut().for_each(|x| *x = value);
    }

    /// Largest absolute interior value.
    pub fn max_abs(&self) -> Real {
        let mut m: Real = 0.0;
        for_each_index([0; D], self.n.map(|n| n as isize), |p| m = m.max(self.get(p).abs()));
        m
    }
}

/// The 2D shorthands.
impl Array<2> {
    pub fn zeros(ni: usize, nj: usize) -> Array<2> {
        Array::zeros_n([ni, nj])
    }

    /// Distance in `data` between `(i, j)` and `(i, j + 1)`.
    #[inline]
    pub fn stride(&self) -> usize {
        self.n[0] + 2 * GHOST
    }

    #[inline]
    pub fn idx(&self, i: isize, j: isize) -> usize {
        self.index([i, j])
    }

    #[inline]
    pub fn at(&self, i: isize, j: isize) -> Real {
        self.data[self.idx(i, j)]
    }

    #[inline]
    pub fn set(&mut self, i: isize, j: isize, value: Real) {
        let k = self.idx(i, j);
        self.data[k] = value;
    }
}

/// How the fluid meets each side of the box.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundaries<const D: usize = 2> {
    /// Periodic along each axis (else closed at both ends, or a channel with `inflow` along x).
    pub periodic: [bool; D],
    /// Tangential speed (m/s, +x) of the upper wall along y, a lid-driven cavity; 0 for a still
    /// wall.
    pub lid_speed: Real,
    /// A channel: `u` at the lower x side, one value per row of cells across it (axis 1
    /// fastest), and a convective outflow at the upper x side. Validation scenes only.
    pub inflow: Option<Vec<Real>>,
}

impl<const D: usize> Boundaries<D> {
    /// A closed box with still no-slip walls (the tank).
    pub fn closed() -> Boundaries<D> {
        Boundaries {
            periodic: [false; D],
            lid_speed: 0.0,
            inflow: None,
        }
    }

    /// The inflow profile's entry for the row through index `p` (clamped into the rows).
    fn inflow_at(profile: &[Real], cells: [usize; D], p: [isize; D]) -> Real {
        let (mut k, mut stride) = (0, 1);
        for a in 1..D {
            k += p[a].clamp(0, cells[a] as isize - 1) as usize * stride;
            stride *= cells[a];
        }
        profile[k]
    }
}

/// The grid's shape: cell counts and sizes, and where its lower corner lies in the scene (its
/// walls are the grid's edges).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout<const D: usize = 2> {
    pub n: [usize; D],
    pub h: [Real; D],
    pub origin: [Real; D],
}

impl<const D: usize> Layout<D> {
    /// Cells of about `spacing` over a box of `size` (cubic to rounding), its corner at the
    /// origin.
    pub fn over(size: [Real; D], spacing: Real) -> Layout<D> {
        let n = size.map(|s| ((s / spacing).round() as usize).max(2));
        Layout {
            n,
            h: std::array::from_fn(|a| size[a] / n[a] as Real),
            origin: [0.0; D],
        }
    }

    /// The same grid moved so that `point` is the centre of a cell: by at most half a cell
    /// along each axis.
    pub fn centred_on_point(self, point: [Real; D]) -> Layout<D> {
        let offset = |x: Real, h: Real| {
            let s = x / h;
            (s - s.floor() - 0.5) * h
        };
        Layout {
            origin: std::array::from_fn(|a| offset(point[a], self.h[a])),
            ..self
        }
    }

    pub fn cells(&self) -> usize {
        self.n.iter().product()
    }

    /// The centre of the cell at `p`.
    ///
    /// (Loops rather than `array::from_fn` in this and the other per-point functions: from_fn
    /// was not inlined there, and cost the 2D grid 5% of its step.)
    #[inline]
    pub fn centre(&self, p: [usize; D]) -> [Real; D] {
        let mut x = [0.0; D];
        for a in 0..D {
            x[a] = self.origin[a] + (p[a] as Real + 0.5) * self.h[a];
        }
        x
    }

    /// The face of component `c` at `p`.
    #[inline]
    pub fn face(&self, c: usize, p: [usize; D]) -> [Real; D] {
        let mut x = self.centre(p);
        x[c] = self.origin[c] + p[c] as Real * self.h[c];
        x
    }

    /// A cell's volume (its area in 2D).
    pub fn cell_volume(&self) -> Real {
        self.h.iter().product()
    }

    /// The area of a face normal to axis `a` (a length in 2D): the other axes' sizes.
    pub fn face_area(&self, a: usize) -> Real {
        (0..D).filter(|&b| b != a).fold(1.0, |s, b| s * self.h[b])
    }

    /// Extent of the faces of component `c`: one more along its own axis.
    pub fn faces(&self, c: usize) -> [usize; D] {
        let mut n = self.n;
        n[c] += 1;
        n
    }

    pub fn component(&self, c: usize) -> Array<D> {
        Array::zeros_n(self.faces(c))
    }

    /// Row-major (axis 0 fastest) position of cell `p` among the cells.
    #[inline]
    pub fn cell_index(&self, p: [usize; D]) -> usize {
        let (mut k, mut stride) = (0, 1);
        for a in 0..D {
            k += p[a] * stride;
            stride *= self.n[a];
        }
        k
    }
}

/// The 2D shorthands.
impl Layout<2> {
    /// Cells of about `spacing` over a `width x height` box (square to rounding).
    pub fn of_box(width: Real, height: Real, spacing: Real) -> Layout<2> {
        Layout::over([width, height], spacing)
    }

    pub fn centred_on(self, point: Vec2) -> Layout<2> {
        self.centred_on_point(point.to_array())
    }

    pub fn nx(&self) -> usize {
        self.n[0]
    }
    pub fn ny(&self) -> usize {
        self.n[1]
    }
    pub fn dx(&self) -> Real {
        self.h[0]
    }
    pub fn dy(&self) -> Real {
        self.h[1]
    }

    pub fn cell_centre(&self, i: usize, j: usize) -> Vec2 {
        Vec2::from_array(self.centre([i, j]))
    }

    pub fn u_face(&self, i: usize, j: usize) -> Vec2 {
        Vec2::from_array(self.face(0, [i, j]))
    }

    pub fn v_face(&self, i: usize, j: usize) -> Vec2 {
        Vec2::from_array(self.face(1, [i, j]))
    }

    pub fn cell_area(&self) -> Real {
        self.cell_volume()
    }
}

/// The velocity on the faces: component `c` on the faces normal to axis `c`.
#[derive(Debug, Clone, PartialEq)]
pub struct Velocity<const D: usize = 2> {
    pub c: [Array<D>; D],
}

impl<const D: usize> Velocity<D> {
    pub fn zeros(l: &Layout<D>) -> Velocity<D> {
        Velocity {
            c: std::array::from_fn(|c| l.component(c)),
        }
    }

    /// The velocity at the centre of cell `p` (average of its faces).
    #[inline]
    pub fn centre(&self, p: [usize; D]) -> [Real; D] {
        let mut q = [0; D];
        for a in 0..D {
            q[a] = p[a] as isize;
        }
        let mut v = [0.0; D];
        for c in 0..D {
            v[c] = 0.5 * (self.c[c].get(q) + self.c[c].get(shifted(q, c, 1)));
        }
        v
    }

    /// Multilinear interpolation of the velocity at the point `x`, each component on its own
    /// lattice of faces (bilinear in 2D, trilinear in 3D), clamped to the faces inside the box.
    pub fn sample_at(&self, l: &Layout<D>, x: [Real; D]) -> [Real; D] {
        let mut v = [0.0; D];
        for c in 0..D {
            let mut at = [0.0; D];
            for a in 0..D {
                let shift = if a == c { 0.0 } else { 0.5 };
                at[a] = (x[a] - l.origin[a]) / l.h[a] - shift;
            }
            v[c] = multilinear(&self.c[c], at);
        }
        v
    }

    /// The largest speed at a cell centre (NaN if any velocity is not finite).
    pub fn max_centre_speed(&self, l: &Layout<D>) -> Real {
        let mut m: Real = 0.0;
        let mut finite = true;
        for_each_index([0; D], l.n.map(|n| n as isize), |p| {
            let v = self.centre(unsigned(p));
            let s = v.iter().map(|x| x * x).sum::<Real>().sqrt();
            finite &= s.is_finite();
            m = m.max(s);
        });
        if finite {
            m
        } else {
            Real::NAN
        }
    }

    /// Fills the ghost layers of every component from the boundary conditions, and sets the
    /// boundary faces' normal velocity (zero at walls, the profile at an inflow).
    ///
    /// Each component is filled axis by axis from the last to the first: along axis `d` over
    /// the interior of the axes still to come and the ghosts of those done, so that corner
    /// ghosts take the values the later axes' rule gives them.
    pub fn apply_boundaries(&mut self, l: &Layout<D>, b: &Boundaries<D>) {
        let g = GHOST as isize;
        for (c, a) in self.c.iter_mut().enumerate() {
            let ext = l.faces(c).map(|n| n as isize);
            let nc = l.n[c] as isize;
            // The normal faces on the two ends of the component's own axis.
            let mut hi = ext;
            hi[c] = 1;
            for_each_index([0; D], hi, |p| {
                let top = shifted(p, c, nc);
                if b.periodic[c] {
                    a.put(top, a.get(p));
                } else {
                    let inflow = match (&b.inflow, c) {
                        (Some(profile), 0) => Boundaries::inflow_at(profile, l.n, p),
                        _ => 0.0,
                    };
                    a.put(p, inflow);
                    if b.inflow.is_none() || c != 0 {
                        a.put(top, 0.0);
                    }
                }
            });
            for d in (0..D).rev() {
                let nd = l.n[d] as isize;
                let mut lo = [0; D];
                let mut hi = ext;
                for e in d + 1..D {
                    lo[e] = -g;
                    hi[e] = ext[e] + g;
                }
                hi[d] = 1;
                // (Written `2 lid - u` even for a still lid, as zero's sign has always come out.)
                let lid = d == 1 && c == 0;
                let inflow = d == 0 && b.inflow.is_some();
                for k in 1..=g {
                    for_each_index(lo, hi, |p| {
                        let at = |i: isize| a.get({
                            let mut q = p;
                            q[d] = i;
                            q
                        });
                        let (low, high, top) = if c == d {
                            // Normal faces: 0 ..= nd, the ends are boundary faces.
                            if b.periodic[d] {
                                (at(nd - k), at(k), nd + k)
                            } else if inflow {
                                let profile = b.inflow.as_deref().unwrap_or_default();
                                let row = Boundaries::inflow_at(profile, l.n, p);
                                (2.0 * row - at(k), at(nd), nd + k)
                            } else {
                                (-at(k), -at(nd - k), nd + k)
                            }
                        } else if b.periodic[d] {
                            (at(nd - k), at(k - 1), nd - 1 + k)
                        } else if inflow {
                            (-at(k - 1), at(nd - 1), nd - 1 + k)
                        } else if lid {
                            (-at(k - 1), 2.0 * b.lid_speed - at(nd - k), nd - 1 + k)
                        } else {
                            (-at(k - 1), -at(nd - k), nd - 1 + k)
                        };
                        let mut q = p;
                        q[d] = -k;
                        a.put(q, low);
                        q[d] = top;
                        a.put(q, high);
                    });
                }
            }
        }
    }
}

/// The 2D shorthands.
impl Velocity<2> {
    /// The velocity at the centre of cell `(i, j)` (average of its faces).
    pub fn at_centre(&self, i: usize, j: usize) -> Vec2 {
        Vec2::from_array(self.centre([i, j]))
    }

    /// Bilinear interpolation of the velocity at a point ([`Velocity::sample_at`]).
    pub fn sample(&self, l: &Layout<2>, p: Vec2) -> Vec2 {
        Vec2::from_array(self.sample_at(l, p.to_array()))
    }
}

/// Multilinear interpolation of `a` at the fractional index `at`, clamped to the interior:
/// the corners of the cell around it are blended along axis 0 first, then axis 1, and so on
/// (in 2D `(1 - t)((1 - s) a00 + s a10) + t((1 - s) a01 + s a11)`).
pub fn multilinear<const D: usize>(a: &Array<D>, at: [Real; D]) -> Real {
    multilinear_of(a.n, |p| a.get(p), at)
}

/// Multilinear interpolation of a cell-centred field (`values` in [`Layout::cell_index`]
/// order) at the point `x`, clamped to the cells' centres.
pub fn sample_cells<const D: usize>(l: &Layout<D>, values: &[Real], x: [Real; D]) -> Real {
    let mut at = [0.0; D];
    for a in 0..D {
        at[a] = (x[a] - l.origin[a]) / l.h[a] - 0.5;
    }
    multilinear_of(l.n, |p| values[l.cell_index(unsigned(p))], at)
}

/// [`multilinear`] over any lattice of extent `n`, its values read by `get`.
fn multilinear_of<const D: usize>(n: [usize; D], get: impl Fn([isize; D]) -> Real, at: [Real; D]) -> Real {
    let (mut lower, mut upper, mut frac) = ([0isize; D], [0isize; D], [0.0; D]);
    for d in 0..D {
        let top = n[d] as isize - 1;
        let f = at[d].clamp(0.0, top as Real);
        lower[d] = f.floor() as isize;
        upper[d] = (lower[d] + 1).min(top);
        frac[d] = f - lower[d] as Real;
    }
    // The 2^D corners, bit d of k choosing the upper index along axis d (at most 3D here).
    debug_assert!(D <= 3, "multilinear interpolation is written for at most 3 axes");
    let mut corners = [0.0; 8];
    let count = 1usize << D;
    for (k, value) in corners.iter_mut().enumerate().take(count) {
        let mut p = lower;
        for d in 0..D {
            if k >> d & 1 == 1 {
                p[d] = upper[d];
            }
        }
        *value = get(p);
    }
    let mut live = count;
    for f in frac {
        live /= 2;
        for k in 0..live {
            corners[k] = (1.0 - f) * corners[2 * k] + f * corners[2 * k + 1];
        }
    }
    corners[0]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Centring a cell on a point moves the grid by at most half a cell, puts a cell centre on
    /// the point, and leaves the cells' sizes and count alone.
    #[test]
    fn a_grid_centred_on_a_point_has_a_cell_centre_there() {
        let l = Layout::of_box(1.0, 0.8, 0.0035);
        for p in [
            Vec2::new(0.5, 0.4),
            Vec2::new(0.4767816, 0.3503517),
            Vec2::new(0.00174, 0.79999),
        ] {
            let c = l.centred_on(p);
            assert_eq!((c.n, c.h), (l.n, l.h));
            assert!(c.origin[0].abs() <= 0.5 * l.dx() && c.origin[1].abs() <= 0.5 * l.dy());
            let i = ((p.x - c.origin[0]) / c.dx() - 0.5).round() as usize;
            let j = ((p.y - c.origin[1]) / c.dy() - 0.5).round() as usize;
            let centre = c.cell_centre(i, j);
            assert!((centre - p).length() < 1e-12, "{centre} vs {p}");
            // Faces and the velocity's sampling follow the origin.
            assert!((c.u_face(i, j) - (centre - Vec2::new(0.5 * c.dx(), 0.0))).length() < 1e-12);
            let mut vel = Velocity::zeros(&c);
            vel.c[0].set(i as isize, j as isize, 1.0);
            assert!((vel.sample(&c, c.u_face(i, j)).x - 1.0).abs() < 1e-12);
        }
    }

    /// The written-out bilinear form the 2D grid used before 0.4.9.
    fn bilinear(a: &Array<2>, fi: Real, fj: Real) -> Real {
        let fi = fi.clamp(0.0, (a.n[0] - 1) as Real);
        let fj = fj.clamp(0.0, (a.n[1] - 1) as Real);
        let (i0, j0) = (fi.floor() as isize, fj.floor() as isize);
        let (i1, j1) = (
            (i0 + 1).min(a.n[0] as isize - 1),
            (j0 + 1).min(a.n[1] as isize - 1),
        );
        let (s, t) = (fi - i0 as Real, fj - j0 as Real);
        (1.0 - t) * ((1.0 - s) * a.at(i0, j0) + s * a.at(i1, j0))
            + t * ((1.0 - s) * a.at(i0, j1) + s * a.at(i1, j1))
    }

    /// The interpolation written over the dimension gives the 2D bilinear form's values to the
    /// bit (inside, on faces and clamped outside), and in 3D reproduces a linear field exactly
    /// on every component's lattice.
    #[test]
    fn multilinear_sampling_is_the_bilinear_form_in_2d_and_exact_for_linear_fields_in_3d() {
        let l = Layout::of_box(0.3, 0.2, 0.013).centred_on(Vec2::new(0.111, 0.07));
        let mut vel = Velocity::zeros(&l);
        for (c, a) in vel.c.iter_mut().enumerate() {
            for_each_index([0; 2], l.faces(c).map(|n| n as isize), |p| {
                a.put(p, ((p[0] * 37 + p[1] * 91 + c as isize * 5) % 17) as Real * 0.173 - 1.0)
            });
        }
        for k in 0..500 {
            let x = Vec2::new(
                -0.02 + 0.34 * ((k * 7919) % 1000) as Real / 1000.0,
                -0.02 + 0.24 * ((k * 104729) % 997) as Real / 997.0,
            );
            let p = x - Vec2::from_array(l.origin);
            let want = Vec2::new(
                bilinear(&vel.c[0], p.x / l.dx(), p.y / l.dy() - 0.5),
                bilinear(&vel.c[1], p.x / l.dx() - 0.5, p.y / l.dy()),
            );
            let got = vel.sample(&l, x);
            assert_eq!(got.to_array().map(Real::to_bits), want.to_array().map(Real::to_bits));
        }
        let l3 = Layout::<3>::over([0.2, 0.15, 0.1], 0.01).centred_on_point([0.103, 0.07, 0.05]);
        let linear = |c: usize, x: [Real; 3]| 0.3 + c as Real + 2.0 * x[0] - 1.5 * x[1] + 0.7 * x[2];
        let mut v3 = Velocity::zeros(&l3);
        for (c, a) in v3.c.iter_mut().enumerate() {
            for_each_index([0; 3], l3.faces(c).map(|n| n as isize), |p| {
                a.put(p, linear(c, l3.face(c, unsigned(p))))
            });
        }
        for k in 0..200 {
            let x = [
                0.02 + 0.16 * ((k * 31) % 97) as Real / 97.0,
                0.02 + 0.11 * ((k * 17) % 89) as Real / 89.0,
                0.02 + 0.06 * ((k * 13) % 83) as Real / 83.0,
            ];
            let got = v3.sample_at(&l3, x);
            for c in 0..3 {
                assert!((got[c] - linear(c, x)).abs() < 1e-12, "{c} {x:?}: {}", got[c]);
            }
        }
    }

    /// The ghosts of a component along an axis are its mirror images through the wall (odd for
    /// no slip), or its periodic images, in 3D as in 2D: a wall face's ghosts cancel the values
    /// inside it, a periodic one's repeat the far side.
    #[test]
    fn ghosts_mirror_walls_and_repeat_periodic_sides_in_three_dimensions() {
        let l = Layout::<3>::over([0.5, 0.4, 0.3], 0.1);
        let bc = Boundaries {
            periodic: [false, true, false],
            ..Boundaries::closed()
        };
        let mut vel = Velocity::zeros(&l);
        for (c, a) in vel.c.iter_mut().enumerate() {
            let ext = l.faces(c).map(|n| n as isize);
            for_each_index([0; 3], ext, |p| {
                a.put(p, 1.0 + (p[0] * 7 + p[1] * 3 + p[2] * 11 + c as isize) as Real)
            });
        }
        vel.apply_boundaries(&l, &bc);
        let n = l.n.map(|n| n as isize);
        for (c, a) in vel.c.iter().enumerate() {
            for_each_index([0; 3], l.faces(c).map(|n| n as isize), |p| {
                // x walls: the wall faces of u are 0, the tangential ghosts odd images.
                if c == 0 && (p[0] == 0 || p[0] == n[0]) {
                    assert_eq!(a.get(p), 0.0);
                }
                if c != 0 && p[0] == 0 {
                    assert_eq!(a.get(shifted(p, 0, -1)), -a.get(p));
                }
                // y periodic: one period away is the same value.
                if c != 1 && p[1] < GHOST as isize {
                    assert_eq!(a.get(shifted(p, 1, n[1])), a.get(p), "{c} {p:?}");
                }
                if c == 1 && p[1] == 0 {
                    assert_eq!(a.get(shifted(p, 1, n[1])), a.get(p));
                }
                // z walls.
                if c != 2 && p[2] == n[2] - 1 {
                    assert_eq!(a.get(shifted(p, 2, 1)), -a.get(p));
                }
            });
        }
    }
}
