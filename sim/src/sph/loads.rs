//! SPH's two estimates of the loads on the object (contract section 3): the gauge pressure
//! integrated over the outline (thesis eq. 4.8; the load of record), and the pair reactions
//! summed per surface cell (the cross-check).

use super::bodies::Solids;
use super::fluid::Fluid;
use super::neighbors::Grid;
use super::physics::{Params, CHUNK};
use crate::geometry::SurfacePoint;
use crate::measure::Loads;
use crate::scene::Object;
use crate::units::{rotate, Real, Vec2};
use rayon::prelude::*;

impl Loads {
    /// Sums the pair reaction forces on the object's particles into their surface cells.
    pub fn of_reactions(solids: &Solids, cells: usize, center_of_gravity: Vec2) -> Loads {
        let mut l = Loads::empty(cells);
        for i in solids.object.clone() {
            l.add(
                solids.cell[i] as usize,
                solids.pos[i] - center_of_gravity,
                solids.force[i],
            );
        }
        l.close()
    }

    /// Integrates the gauge pressure `p - p_b` over the object's outline (thesis eq. 4.8).
    pub fn of_surface_pressure(
        object: &Object,
        points: &[SurfacePoint],
        fluid: &Fluid,
        grid: &Grid,
        prm: &Params,
    ) -> Loads {
        let k = prm.kernel;
        let support = k.support();
        let pressures: Vec<Real> = points
            .par_iter()
            .with_min_len(CHUNK / 8)
            .map(|pt| {
                let x = object.to_world(pt.local);
                let (mut sw, mut sp) = (0.0, 0.0);
                grid.for_each_fluid(x, &fluid.pos, support, |f, xf, r| {
                    let wv = k.w(r) * fluid.mass / fluid.rho[f];
                    sw += wv;
                    // Carried from the particle to the point along the hydrostatic gradient
                    // (zero without gravity), as the solid boundary does (Adami et al. 2012).
                    sp += wv * (fluid.pressure[f] + fluid.rho[f] * prm.gravity.dot(xf));
                });
                // A point the fluid has left (squeezed out of a closing gap) carries no load.
                if sw > 1e-3 {
                    sp / sw - prm.eos.background
                } else {
                    0.0
                }
            })
            .collect();
        let cog = object.center_of_gravity();
        let mut l = Loads::empty(object.shape.cell_count());
        for (pt, p) in points.iter().zip(pressures) {
            let x = object.to_world(pt.local);
            let f = -rotate(pt.normal, object.angle) * (p * pt.length);
            l.add(pt.cell, x - cog, f);
        }
        l.close()
    }
}
