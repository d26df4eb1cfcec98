//! The fluid particles: a structure of arrays, filled on a lattice that continues the tank
//! walls' lattice, and reordered by neighbour cell every step for memory locality.

use crate::units::{Real, Vec2};

#[derive(Debug, Clone, Default)]
pub struct Fluid {
    pub pos: Vec<Vec2>,
    pub vel: Vec<Vec2>,
    /// Density (kg/m^3), integrated by the continuity equation.
    pub rho: Vec<Real>,
    /// Pressure from the equation of state (Pa).
    pub pressure: Vec<Real>,
    /// Acceleration of the last force evaluation (m/s^2).
    pub acc: Vec<Vec2>,
    /// Density rate of the last evaluation (kg/m^3/s).
    pub drho: Vec<Real>,
    /// Concentration gradient for particle shifting, from the last density evaluation (1/m).
    pub shift_dir: Vec<Vec2>,
    /// Kernel sum `sum_j V_j W_ij` over fluid and solids, self included, from the last density
    /// evaluation: 1 inside the water, about 0.5 at a free surface.
    pub kernel_sum: Vec<Real>,
    /// Mass of every particle (kg per metre of depth): rho0 times its lattice cell's area.
    pub mass: Real,
    scratch_vec: Vec<Vec2>,
    scratch_real: Vec<Real>,
}

impl Fluid {
    /// Fluid at rest at density `rho0` on the lattice `(i + 1/2, j + 1/2) * lattice` inside
    /// `[0, nx) x [0, ny)` wherever `keep` says there is water.
    pub fn fill(
        nx: usize,
        ny: usize,
        lattice: Vec2,
        rho0: Real,
        keep: impl Fn(Vec2) -> bool,
    ) -> Fluid {
        let mut pos = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                let p = Vec2::new((i as Real + 0.5) * lattice.x, (j as Real + 0.5) * lattice.y);
                if keep(p) {
                    pos.push(p);
                }
            }
        }
        let n = pos.len();
        Fluid {
            pos,
            vel: vec![Vec2::ZERO; n],
            rho: vec![rho0; n],
            pressure: vec![0.0; n],
            acc: vec![Vec2::ZERO; n],
            drho: vec![0.0; n],
            shift_dir: vec![Vec2::ZERO; n],
            kernel_sum: vec![1.0; n],
            mass: rho0 * lattice.x * lattice.y,
            scratch_vec: Vec::new(),
            scratch_real: Vec::new(),
        }
    }

    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Reorders every per-particle array so that new index `k` holds old particle `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        fn apply<T: Copy>(v: &mut Vec<T>, scratch: &mut Vec<T>, order: &[u32]) {
            scratch.clear();
            scratch.extend(order.iter().map(|&k| v[k as usize]));
            std::mem::swap(v, scratch);
        }
        apply(&mut self.pos, &mut self.scratch_vec, order);
        apply(&mut self.vel, &mut self.scratch_vec, order);
        apply(&mut self.acc, &mut self.scratch_vec, order);
        apply(&mut self.shift_dir, &mut self.scratch_vec, order);
        apply(&mut self.rho, &mut self.scratch_real, order);
        apply(&mut self.pressure, &mut self.scratch_real, order);
        apply(&mut self.drho, &mut self.scratch_real, order);
        apply(&mut self.kernel_sum, &mut self.scratch_real, order);
    }

    /// Total kinetic energy (J per metre).
    pub fn kinetic_energy(&self) -> Real {
        0.5 * self.mass * self.vel.iter().map(|v| v.length_squared()).sum::<Real>()
    }
}
