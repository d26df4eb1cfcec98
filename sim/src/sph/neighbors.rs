//! Neighbour search by cell lists (thesis figure 6.3): square cells as wide as the kernel
//! support, so every neighbour of a particle lies in its own cell or the eight around it.
//!
//! Fluid particles are physically reordered by cell every step, so a cell's fluid is one
//! contiguous slice; solids, fewer and partly static, are binned through an index array.
//! Iteration order is fixed (cells row by row, then index order), so a particle's sums do not
//! depend on how many threads run: serial and parallel runs agree bit for bit.
//!
//! A grid may be periodic in x (validation channels): its columns then tile `[0, W)` exactly,
//! the neighbour block wraps around, and every pair vector is the nearest image.

use crate::sph::bodies::Solids;
use crate::sph::fluid::Fluid;
use crate::units::{Real, Vec2};
use rayon::prelude::*;

#[derive(Debug, Clone)]
pub struct Grid {
    origin: Vec2,
    cell: Real,
    /// Column width: `cell`, or `W / nx` when periodic.
    cell_x: Real,
    /// The period `W` in x, if periodic.
    period: Option<Real>,
    nx: usize,
    ny: usize,
    fluid_start: Vec<u32>,
    solid_start: Vec<u32>,
    solid_index: Vec<u32>,
    keys: Vec<u32>,
    order: Vec<u32>,
}

/// Neighbours as `(index, x_i - x_j)` (the nearest image in a periodic grid), in the order
/// [`Grid::for_each_fluid`] and [`Grid::for_each_solid`] visit them.
pub type Hits = Vec<(u32, Vec2)>;

/// Fluid particles per block of [`Pairs`], the blocks the passes share out between threads.
const PAIR_BLOCK: usize = 256;

/// Every fluid particle's fluid and solid neighbours within the kernel's support, found once
/// per step after the particles are binned ([`Pairs::find`]), so that the continuity and the
/// momentum passes, which run at the same positions, search the cells once between them and
/// loop over the pairs directly instead of through a closure per pair.
#[derive(Debug, Clone, Default)]
pub struct Pairs {
    blocks: Vec<PairBlock>,
}

/// The pairs of [`PAIR_BLOCK`] consecutive fluid particles.
#[derive(Debug, Clone, Default)]
struct PairBlock {
    fluid: Hits,
    /// Where each particle's fluid neighbours end in `fluid`.
    fluid_end: Vec<u32>,
    solid: Hits,
    solid_end: Vec<u32>,
}

/// One fluid particle's neighbours: `(index, x_i - x_j)`, itself left out.
pub struct Neighbourhood<'a> {
    pub fluid: &'a [(u32, Vec2)],
    pub solid: &'a [(u32, Vec2)],
}

impl Pairs {
    /// Finds the neighbours within `radius` of every fluid particle at `fluid` (binned in
    /// `grid`) among the fluid and the solids at `solid`.
    pub fn find(&mut self, grid: &Grid, fluid: &[Vec2], solid: &[Vec2], radius: Real) {
        let n = fluid.len();
        self.blocks
            .resize_with(n.div_ceil(PAIR_BLOCK), PairBlock::default);
        self.blocks.par_iter_mut().enumerate().for_each(|(b, block)| {
            block.fluid.clear();
            block.fluid_end.clear();
            block.solid.clear();
            block.solid_end.clear();
            for i in b * PAIR_BLOCK..((b + 1) * PAIR_BLOCK).min(n) {
                grid.fluid_within(fluid[i], fluid, radius, i, &mut block.fluid);
                block.fluid_end.push(block.fluid.len() as u32);
                grid.solid_within(fluid[i], solid, radius, &mut block.solid);
                block.solid_end.push(block.solid.len() as u32);
            }
        });
    }

    /// `f(i, neighbourhood of i)` for every fluid particle `i`, in parallel, collected in order.
    pub fn map<T: Send>(&self, f: impl Fn(usize, Neighbourhood) -> T + Sync) -> Vec<T> {
        self.blocks
            .par_iter()
            .enumerate()
            .flat_map_iter(|(b, block)| {
                let f = &f;
                (0..block.fluid_end.len()).map(move |k| {
                    let start = |ends: &[u32]| if k == 0 { 0 } else { ends[k - 1] as usize };
                    let (f0, f1) = (start(&block.fluid_end), block.fluid_end[k] as usize);
                    let (s0, s1) = (start(&block.solid_end), block.solid_end[k] as usize);
                    f(
                        b * PAIR_BLOCK + k,
                        Neighbourhood {
                            fluid: &block.fluid[f0..f1],
                            solid: &block.solid[s0..s1],
                        },
                    )
                })
            })
            .collect()
    }
}

/// A particle that left the grid: the simulation has gone wrong.
#[derive(Debug, Clone, Copy)]
pub struct OutOfGrid {
    pub position: Vec2,
}

impl Grid {
    /// A grid covering `[lo, hi]` with cells of side `cell` (at least the kernel support).
    pub fn new(lo: Vec2, hi: Vec2, cell: Real) -> Grid {
        let nx = ((hi.x - lo.x) / cell).ceil() as usize + 1;
        let ny = ((hi.y - lo.y) / cell).ceil() as usize + 1;
        Grid {
            origin: lo,
            cell,
            cell_x: cell,
            period: None,
            nx,
            ny,
            fluid_start: vec![0; nx * ny + 1],
            solid_start: vec![0; nx * ny + 1],
            solid_index: Vec::new(),
            keys: Vec::new(),
            order: Vec::new(),
        }
    }

    /// A grid periodic in x with period `width`, covering `y` in `[lo_y, hi_y]`, cells at least
    /// `cell` wide (at least three columns).
    pub fn periodic_x(width: Real, lo_y: Real, hi_y: Real, cell: Real) -> Grid {
        let nx = ((width / cell).floor() as usize).max(3);
        let mut g = Grid::new(Vec2::new(0.0, lo_y), Vec2::new(width, hi_y), cell);
        g.nx = nx;
        g.cell_x = width / nx as Real;
        g.period = Some(width);
        g.fluid_start = vec![0; nx * g.ny + 1];
        g.solid_start = vec![0; nx * g.ny + 1];
        g
    }

    /// The period in x, if the grid is periodic.
    pub fn period(&self) -> Option<Real> {
        self.period
    }

    #[inline]
    fn scaled(&self, p: Vec2) -> Vec2 {
        let d = p - self.origin;
        Vec2::new(d.x / self.cell_x, d.y / self.cell)
    }

    #[inline]
    fn coords(&self, p: Vec2) -> Option<(usize, usize)> {
        let q = self.scaled(p);
        if !(q.x >= 0.0 && q.y >= 0.0) {
            return None; // also catches NaN
        }
        let (i, j) = (q.x as usize, q.y as usize);
        (i < self.nx && j < self.ny).then_some((i, j))
    }

    /// Counting sort of `positions` by cell: fills `start` (prefix sums) and `self.order`.
    fn bin(&mut self, positions: &[Vec2], which: Bin) -> Result<(), OutOfGrid> {
        let ncell = self.nx * self.ny;
        self.keys.clear();
        for p in positions {
            let (i, j) = self.coords(*p).ok_or(OutOfGrid { position: *p })?;
            self.keys.push((j * self.nx + i) as u32);
        }
        let start = match which {
            Bin::Fluid => &mut self.fluid_start,
            Bin::Solid => &mut self.solid_start,
        };
        start.iter_mut().for_each(|c| *c = 0);
        for &k in &self.keys {
            start[k as usize + 1] += 1;
        }
        for c in 0..ncell {
            start[c + 1] += start[c];
        }
        self.order.clear();
        self.order.resize(positions.len(), 0);
        let mut next = start[..ncell].to_vec();
        for (idx, &k) in self.keys.iter().enumerate() {
            let slot = &mut next[k as usize];
            self.order[*slot as usize] = idx as u32;
            *slot += 1;
        }
        Ok(())
    }

    /// Reorders the fluid by cell and bins the solids. Fails if any particle left the grid.
    pub fn rebuild(&mut self, fluid: &mut Fluid, solids: &Solids) -> Result<(), OutOfGrid> {
        self.bin(&fluid.pos, Bin::Fluid)?;
        let order = std::mem::take(&mut self.order);
        fluid.permute(&order);
        self.order = order;
        self.bin(&solids.pos, Bin::Solid)?;
        std::mem::swap(&mut self.solid_index, &mut self.order);
        Ok(())
    }

    /// The 3x3 block of cells around `p`, clamped to the grid.
    #[inline]
    fn block(&self, p: Vec2) -> (usize, usize, usize, usize) {
        let q = self.scaled(p);
        let i = (q.x.max(0.0) as usize).min(self.nx - 1);
        let j = (q.y.max(0.0) as usize).min(self.ny - 1);
        (
            i.saturating_sub(1),
            (i + 1).min(self.nx - 1),
            j.saturating_sub(1),
            (j + 1).min(self.ny - 1),
        )
    }

    /// Calls `f(j, x_i - x_j, r)` for every fluid particle `j` within `radius` of `p`.
    #[inline]
    pub fn for_each_fluid(
        &self,
        p: Vec2,
        pos: &[Vec2],
        radius: Real,
        mut f: impl FnMut(usize, Vec2, Real),
    ) {
        let r2max = radius * radius;
        if let Some(w) = self.period {
            return self.for_each_periodic(p, w, r2max, &self.fluid_start, |k| (k, pos[k]), f);
        }
        let (i0, i1, j0, j1) = self.block(p);
        for cj in j0..=j1 {
            // A row's cells are adjacent, so the fluid of cells i0..=i1 is one slice.
            let a = self.fluid_start[cj * self.nx + i0] as usize;
            let b = self.fluid_start[cj * self.nx + i1 + 1] as usize;
            for (k, q) in pos[a..b].iter().enumerate() {
                let d = p - *q;
                let r2 = d.length_squared();
                if r2 < r2max {
                    f(a + k, d, r2.sqrt());
                }
            }
        }
    }

    /// Appends to `hits` the fluid particles but `skip` within `radius` of `p`, as
    /// [`Grid::for_each_fluid`] finds them.
    #[inline]
    fn fluid_within(&self, p: Vec2, pos: &[Vec2], radius: Real, skip: usize, hits: &mut Hits) {
        let r2max = radius * radius;
        if let Some(w) = self.period {
            let at = |k| (k, pos[k]);
            return self.for_each_periodic(p, w, r2max, &self.fluid_start, at, |j, d, _| {
                if j != skip {
                    hits.push((j as u32, d))
                }
            });
        }
        let (i0, i1, j0, j1) = self.block(p);
        for cj in j0..=j1 {
            let a = self.fluid_start[cj * self.nx + i0] as usize;
            let b = self.fluid_start[cj * self.nx + i1 + 1] as usize;
            sift(p, &pos[a..b], a, skip, r2max, hits);
        }
    }

    /// Appends to `hits` the solid particles within `radius` of `p`, as
    /// [`Grid::for_each_solid`] finds them.
    #[inline]
    fn solid_within(&self, p: Vec2, pos: &[Vec2], radius: Real, hits: &mut Hits) {
        self.for_each_solid(p, pos, radius, |w, d, _| hits.push((w as u32, d)));
    }

    /// Calls `f(w, x_i - x_w, r)` for every solid particle `w` within `radius` of `p`.
    #[inline]
    pub fn for_each_solid(
        &self,
        p: Vec2,
        pos: &[Vec2],
        radius: Real,
        mut f: impl FnMut(usize, Vec2, Real),
    ) {
        let r2max = radius * radius;
        if let Some(w) = self.period {
            let index = &self.solid_index;
            return self.for_each_periodic(
                p,
                w,
                r2max,
                &self.solid_start,
                |k| (index[k] as usize, pos[index[k] as usize]),
                f,
            );
        }
        let (i0, i1, j0, j1) = self.block(p);
        for cj in j0..=j1 {
            let a = self.solid_start[cj * self.nx + i0] as usize;
            let b = self.solid_start[cj * self.nx + i1 + 1] as usize;
            for &w in &self.solid_index[a..b] {
                let d = p - pos[w as usize];
                let r2 = d.length_squared();
                if r2 < r2max {
                    f(w as usize, d, r2.sqrt());
                }
            }
        }
    }
}

impl Grid {
    /// The periodic neighbour loop: the three wrapped columns of each of the three rows, each
    /// pair vector the nearest image. `at(k)` gives the particle index and position of binned
    /// slot `k`.
    #[inline]
    fn for_each_periodic(
        &self,
        p: Vec2,
        width: Real,
        r2max: Real,
        start: &[u32],
        at: impl Fn(usize) -> (usize, Vec2),
        mut f: impl FnMut(usize, Vec2, Real),
    ) {
        let q = self.scaled(p);
        let i = (q.x.max(0.0) as usize).min(self.nx - 1);
        let j = (q.y.max(0.0) as usize).min(self.ny - 1);
        let (j0, j1) = (j.saturating_sub(1), (j + 1).min(self.ny - 1));
        let columns = [(i + self.nx - 1) % self.nx, i, (i + 1) % self.nx];
        for cj in j0..=j1 {
            for ci in columns {
                let c = cj * self.nx + ci;
                for k in start[c] as usize..start[c + 1] as usize {
                    let (idx, x) = at(k);
                    let mut d = p - x;
                    d.x -= width * (d.x / width).round();
                    let r2 = d.length_squared();
                    if r2 < r2max {
                        f(idx, d, r2.sqrt());
                    }
                }
            }
        }
    }
}

/// Appends `(offset + k, p - q_k)` to `hits` for every `q_k` of `candidates` closer than
/// `sqrt(r2max)` but `offset + k = skip`, in order. About a third of a 3x3 block of cells as
/// wide as the support lies within it, at random, so a branch per candidate would be
/// mispredicted about as often as not: every candidate is written and the count advanced by
/// the test instead.
#[inline]
fn sift(p: Vec2, candidates: &[Vec2], offset: usize, skip: usize, r2max: Real, hits: &mut Hits) {
    let base = hits.len();
    hits.resize(base + candidates.len(), (0, Vec2::ZERO));
    let mut n = base;
    for (k, q) in candidates.iter().enumerate() {
        let d = p - *q;
        hits[n] = ((offset + k) as u32, d);
        n += (d.length_squared() < r2max && offset + k != skip) as usize;
    }
    hits.truncate(n);
}

#[derive(Clone, Copy)]
enum Bin {
    Fluid,
    Solid,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cell list finds exactly the pairs a brute-force search finds.
    #[test]
    fn finds_the_same_neighbours_as_brute_force() {
        let lattice = Vec2::splat(0.01);
        let mut fluid = Fluid::fill(30, 20, lattice, 1000.0, |p| {
            (p.x * 7.3 + p.y * 3.1).sin() > -0.5
        });
        // Jitter positions deterministically.
        for (k, p) in fluid.pos.iter_mut().enumerate() {
            *p += Vec2::new(((k * 37) % 11) as Real, ((k * 53) % 7) as Real) * 3e-4;
        }
        let solids = Solids::default();
        let radius = 0.026;
        let mut grid = Grid::new(Vec2::splat(-0.05), Vec2::new(0.35, 0.25), radius);
        grid.rebuild(&mut fluid, &solids).expect("inside grid");
        for i in 0..fluid.len() {
            let mut found = Vec::new();
            grid.for_each_fluid(fluid.pos[i], &fluid.pos, radius, |j, _, _| found.push(j));
            found.sort_unstable();
            let brute: Vec<usize> = (0..fluid.len())
                .filter(|&j| (fluid.pos[i] - fluid.pos[j]).length() < radius)
                .collect();
            assert_eq!(found, brute, "particle {i}");
        }
    }

    /// `Pairs` holds, for every fluid particle, exactly the fluid pairs (itself left out) and
    /// the solid pairs a brute-force search finds, with their separation vectors, in a plain
    /// and in a periodic grid.
    #[test]
    fn the_pairs_are_the_brute_force_pairs() {
        let lattice = Vec2::splat(0.01);
        let width = 0.2;
        let radius = 0.026;
        let mut fluid = Fluid::fill(20, 12, lattice, 1000.0, |p| {
            (p.x * 7.3 + p.y * 3.1).sin() > -0.5
        });
        for (k, p) in fluid.pos.iter_mut().enumerate() {
            *p += Vec2::new(((k * 37) % 11) as Real, ((k * 53) % 7) as Real) * 3e-4;
            p.x = p.x.rem_euclid(width);
        }
        let mut solids = Solids::default();
        for k in 0..15 {
            solids.pos.push(Vec2::new(0.013 * k as Real, -0.004));
        }
        let plain = Grid::new(Vec2::splat(-0.05), Vec2::new(0.25, 0.17), radius);
        let periodic = Grid::periodic_x(width, -0.05, 0.17, radius);
        for (mut grid, wrap) in [(plain, false), (periodic, true)] {
            grid.rebuild(&mut fluid, &solids).expect("inside grid");
            let sep = |a: Vec2, b: Vec2| {
                let d = a - b;
                if wrap {
                    Vec2::new(d.x - width * (d.x / width).round(), d.y)
                } else {
                    d
                }
            };
            let mut pairs = Pairs::default();
            pairs.find(&grid, &fluid.pos, &solids.pos, radius);
            let found = pairs.map(|_, n| (n.fluid.to_vec(), n.solid.to_vec()));
            for (i, (near, walls)) in found.iter().enumerate() {
                let brute = |pos: &[Vec2], skip: Option<usize>| -> Vec<(u32, Vec2)> {
                    let mut v: Vec<(u32, Vec2)> = (0..pos.len())
                        .filter(|&j| Some(j) != skip)
                        .map(|j| (j as u32, sep(fluid.pos[i], pos[j])))
                        .filter(|(_, d)| d.length() < radius)
                        .collect();
                    v.sort_by_key(|h| h.0);
                    v
                };
                let sorted = |h: &[(u32, Vec2)]| {
                    let mut v = h.to_vec();
                    v.sort_by_key(|h| h.0);
                    v
                };
                assert_eq!(sorted(near), brute(&fluid.pos, Some(i)), "fluid, particle {i}");
                assert_eq!(sorted(walls), brute(&solids.pos, None), "solids, particle {i}");
            }
        }
    }

    /// A periodic grid finds exactly the pairs a brute-force nearest-image search finds, across
    /// the seam too.
    #[test]
    fn periodic_grid_finds_the_nearest_images() {
        let lattice = Vec2::splat(0.01);
        let width = 0.1;
        let mut fluid = Fluid::fill(10, 12, lattice, 1000.0, |_| true);
        for (k, p) in fluid.pos.iter_mut().enumerate() {
            *p += Vec2::new(((k * 37) % 11) as Real, ((k * 53) % 7) as Real) * 3e-4;
            p.x = p.x.rem_euclid(width);
        }
        let radius = 0.026;
        let mut grid = Grid::periodic_x(width, -0.05, 0.17, radius);
        grid.rebuild(&mut fluid, &Solids::default())
            .expect("inside grid");
        let image = |d: Vec2| Vec2::new(d.x - width * (d.x / width).round(), d.y);
        for i in 0..fluid.len() {
            let mut found = Vec::new();
            grid.for_each_fluid(fluid.pos[i], &fluid.pos, radius, |j, _, _| found.push(j));
            found.sort_unstable();
            let brute: Vec<usize> = (0..fluid.len())
                .filter(|&j| image(fluid.pos[i] - fluid.pos[j]).length() < radius)
                .collect();
            assert_eq!(found, brute, "particle {i}");
        }
    }
}
