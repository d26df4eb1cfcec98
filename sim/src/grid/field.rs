//! Storage of the staggered (MAC, Harlow & Welch 1965) grid: cell-centred scalars and the two
//! face-centred velocity components, each padded with [`GHOST`] layers that the boundary
//! conditions fill, so that every stencil reads its neighbours without a branch.
//!
//! Indexing (cell size `dx` x `dy`, `nx` x `ny` cells over `[0, W] x [0, H]`):
//! - a scalar `(i, j)` sits at the cell centre `((i + 1/2) dx, (j + 1/2) dy)`, `i < nx, j < ny`;
//! - `u(i, j)` on the vertical face at `(i dx, (j + 1/2) dy)`, `i <= nx, j < ny`;
//! - `v(i, j)` on the horizontal face at `((i + 1/2) dx, j dy)`, `i < nx, j <= ny`.

use crate::units::{Real, Vec2};

/// Ghost layers on every side: the limited upwind stencils reach two faces away.
pub const GHOST: usize = 2;

/// A 2D array of `ni x nj` interior values with [`GHOST`] layers around them, row-major in `j`.
#[derive(Debug, Clone, PartialEq)]
pub struct Array {
    pub ni: usize,
    pub nj: usize,
    pub data: Vec<Real>,
}

impl Array {
    pub fn zeros(ni: usize, nj: usize) -> Array {
        Array {
            ni,
            nj,
            data: vec![0.0; (ni + 2 * GHOST) * (nj + 2 * GHOST)],
        }
    }

    /// Distance in `data` between `(i, j)` and `(i, j + 1)`.
    #[inline]
    pub fn stride(&self) -> usize {
        self.ni + 2 * GHOST
    }

    /// Position in `data` of `(i, j)`; `i, j` may reach `GHOST` layers outside.
    #[inline]
    pub fn idx(&self, i: isize, j: isize) -> usize {
        let g = GHOST as isize;
        ((j + g) * self.stride() as isize + i + g) as usize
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

    /// The interior row `j` as a mutable slice of `ni` values.
    pub fn row_mut(&mut self, j: usize) -> &mut [Real] {
        let start = self.idx(0, j as isize);
        let ni = self.ni;
        &mut self.data[start..start + ni]
    }

    pub fn fill(&mut self, value: Real) {
        self.data.iter_mut().for_each(|x| *x = value);
    }

    /// Largest absolute interior value.
    pub fn max_abs(&self) -> Real {
        (0..self.nj)
            .flat_map(|j| (0..self.ni).map(move |i| (i, j)))
            .map(|(i, j)| self.at(i as isize, j as isize).abs())
            .fold(0.0, Real::max)
    }
}

/// How the fluid meets each side of the box.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundaries {
    /// Periodic in x (else closed at both sides, or a channel with `inflow`).
    pub periodic_x: bool,
    /// Periodic in y (else closed at the bottom and the top).
    pub periodic_y: bool,
    /// Tangential speed of the top wall (m/s, +x), a lid-driven cavity; 0 for a still wall.
    pub lid_speed: Real,
    /// A channel: `u` at the left side, one value per row (an inflow profile), and a
    /// convective outflow at the right side. Validation scenes only.
    pub inflow: Option<Vec<Real>>,
}

impl Boundaries {
    /// A closed box with still no-slip walls (the tank).
    pub fn closed() -> Boundaries {
        Boundaries {
            periodic_x: false,
            periodic_y: false,
            lid_speed: 0.0,
            inflow: None,
        }
    }
}

/// The grid's shape: cell counts and sizes, and where its lower-left corner lies in the
/// scene (its walls are the grid's edges).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    pub nx: usize,
    pub ny: usize,
    pub dx: Real,
    pub dy: Real,
    pub origin: Vec2,
}

impl Layout {
    /// Cells of about `spacing` over a `width x height` box (square to rounding).
    pub fn of_box(width: Real, height: Real, spacing: Real) -> Layout {
        let nx = ((width / spacing).round() as usize).max(2);
        let ny = ((height / spacing).round() as usize).max(2);
        Layout {
            nx,
            ny,
            dx: width / nx as Real,
            dy: height / ny as Real,
            origin: Vec2::ZERO,
        }
    }

    /// The same grid moved so that `point` is the centre of a cell: by at most half a cell in
    /// each direction.
    pub fn centred_on(self, point: Vec2) -> Layout {
        let offset = |x: Real, h: Real| {
            let s = x / h;
            (s - s.floor() - 0.5) * h
        };
        Layout {
            origin: Vec2::new(offset(point.x, self.dx), offset(point.y, self.dy)),
            ..self
        }
    }

    pub fn cells(&self) -> usize {
        self.nx * self.ny
    }

    pub fn cell_centre(&self, i: usize, j: usize) -> Vec2 {
        self.origin + Vec2::new((i as Real + 0.5) * self.dx, (j as Real + 0.5) * self.dy)
    }

    pub fn u_face(&self, i: usize, j: usize) -> Vec2 {
        self.origin + Vec2::new(i as Real * self.dx, (j as Real + 0.5) * self.dy)
    }

    pub fn v_face(&self, i: usize, j: usize) -> Vec2 {
        self.origin + Vec2::new((i as Real + 0.5) * self.dx, j as Real * self.dy)
    }

    pub fn cell_area(&self) -> Real {
        self.dx * self.dy
    }

    pub fn scalar(&self) -> Array {
        Array::zeros(self.nx, self.ny)
    }
    pub fn u_array(&self) -> Array {
        Array::zeros(self.nx + 1, self.ny)
    }
    pub fn v_array(&self) -> Array {
        Array::zeros(self.nx, self.ny + 1)
    }
}

/// The velocity on the faces.
#[derive(Debug, Clone, PartialEq)]
pub struct Velocity {
    pub u: Array,
    pub v: Array,
}

impl Velocity {
    pub fn zeros(l: &Layout) -> Velocity {
        Velocity {
            u: l.u_array(),
            v: l.v_array(),
        }
    }

    /// The largest speed at a cell centre (NaN if any velocity is not finite).
    pub fn max_centre_speed(&self, l: &Layout) -> Real {
        let mut m: Real = 0.0;
        for j in 0..l.ny {
            for i in 0..l.nx {
                let s = self.at_centre(i, j).length();
                if !s.is_finite() {
                    return Real::NAN;
                }
                m = m.max(s);
            }
        }
        m
    }

    /// The velocity at the centre of cell `(i, j)` (average of its faces).
    pub fn at_centre(&self, i: usize, j: usize) -> Vec2 {
        let (i, j) = (i as isize, j as isize);
        Vec2::new(
            0.5 * (self.u.at(i, j) + self.u.at(i + 1, j)),
            0.5 * (self.v.at(i, j) + self.v.at(i, j + 1)),
        )
    }

    /// Bilinear interpolation of the velocity at a point (each component on its own lattice).
    pub fn sample(&self, l: &Layout, p: Vec2) -> Vec2 {
        let p = p - l.origin;
        Vec2::new(
            bilinear(&self.u, p.x / l.dx, p.y / l.dy - 0.5),
            bilinear(&self.v, p.x / l.dx - 0.5, p.y / l.dy),
        )
    }

    /// Fills the ghost layers of both components from the boundary conditions, and sets the
    /// boundary faces' normal velocity (zero at walls, the profile at an inflow).
    pub fn apply_boundaries(&mut self, l: &Layout, b: &Boundaries) {
        let (nx, ny) = (l.nx as isize, l.ny as isize);
        let g = GHOST as isize;
        let (u, v) = (&mut self.u, &mut self.v);
        // Normal faces on the sides.
        if b.periodic_x {
            for j in 0..ny {
                u.set(nx, j, u.at(0, j));
            }
        } else {
            for j in 0..ny {
                let inflow = b.inflow.as_ref().map_or(0.0, |p| p[j as usize]);
                u.set(0, j, inflow);
                if b.inflow.is_none() {
                    u.set(nx, j, 0.0);
                }
            }
        }
        if b.periodic_y {
            for i in 0..nx {
                v.set(i, ny, v.at(i, 0));
            }
        } else {
            for i in 0..nx {
                v.set(i, 0, 0.0);
                v.set(i, ny, 0.0);
            }
        }
        // y ghosts (rows below 0 and above the top), interior columns.
        for k in 1..=g {
            for i in 0..=nx {
                let (lo, hi) = if b.periodic_y {
                    (u.at(i, ny - k), u.at(i, k - 1))
                } else {
                    (-u.at(i, k - 1), 2.0 * b.lid_speed - u.at(i, ny - k))
                };
                u.set(i, -k, lo);
                u.set(i, ny - 1 + k, hi);
            }
            for i in 0..nx {
                let (lo, hi) = if b.periodic_y {
                    (v.at(i, ny - k), v.at(i, k))
                } else {
                    (-v.at(i, k), -v.at(i, ny - k))
                };
                v.set(i, -k, lo);
                v.set(i, ny + k, hi);
            }
        }
        // x ghosts, every row including the y ghosts.
        for k in 1..=g {
            for j in -g..ny + g {
                let (lo, hi) = if b.periodic_x {
                    (u.at(nx - k, j), u.at(k, j))
                } else if let Some(p) = &b.inflow {
                    let jj = j.clamp(0, ny - 1) as usize;
                    (2.0 * p[jj] - u.at(k, j), u.at(nx, j))
                } else {
                    (-u.at(k, j), -u.at(nx - k, j))
                };
                u.set(-k, j, lo);
                u.set(nx + k, j, hi);
            }
            for j in -g..ny + 1 + g {
                let (lo, hi) = if b.periodic_x {
                    (v.at(nx - k, j), v.at(k - 1, j))
                } else if b.inflow.is_some() {
                    (-v.at(k - 1, j), v.at(nx - 1, j))
                } else {
                    (-v.at(k - 1, j), -v.at(nx - k, j))
                };
                v.set(-k, j, lo);
                v.set(nx - 1 + k, j, hi);
            }
        }
    }

    /// Largest speed at a cell centre.
    pub fn max_speed(&self, l: &Layout) -> Real {
        (0..l.ny)
            .flat_map(|j| (0..l.nx).map(move |i| (i, j)))
            .map(|(i, j)| self.at_centre(i, j).length())
            .fold(0.0, Real::max)
    }
}

/// Bilinear interpolation of `a` at fractional index `(fi, fj)`, clamped to the interior.
pub fn bilinear(a: &Array, fi: Real, fj: Real) -> Real {
    let fi = fi.clamp(0.0, (a.ni - 1) as Real);
    let fj = fj.clamp(0.0, (a.nj - 1) as Real);
    let (i0, j0) = (fi.floor() as isize, fj.floor() as isize);
    let (i1, j1) = (
        (i0 + 1).min(a.ni as isize - 1),
        (j0 + 1).min(a.nj as isize - 1),
    );
    let (s, t) = (fi - i0 as Real, fj - j0 as Real);
    (1.0 - t) * ((1.0 - s) * a.at(i0, j0) + s * a.at(i1, j0))
        + t * ((1.0 - s) * a.at(i0, j1) + s * a.at(i1, j1))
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
            assert_eq!((c.nx, c.ny, c.dx, c.dy), (l.nx, l.ny, l.dx, l.dy));
            assert!(c.origin.x.abs() <= 0.5 * l.dx && c.origin.y.abs() <= 0.5 * l.dy);
            let i = ((p.x - c.origin.x) / c.dx - 0.5).round() as usize;
            let j = ((p.y - c.origin.y) / c.dy - 0.5).round() as usize;
            let centre = c.cell_centre(i, j);
            assert!((centre - p).length() < 1e-12, "{centre} vs {p}");
            // Faces and the velocity's sampling follow the origin.
            assert!((c.u_face(i, j) - (centre - Vec2::new(0.5 * c.dx, 0.0))).length() < 1e-12);
            let mut vel = Velocity::zeros(&c);
            vel.u.set(i as isize, j as isize, 1.0);
            assert!((vel.sample(&c, c.u_face(i, j)).x - 1.0).abs() < 1e-12);
        }
    }
}
