//! Timing the grid's flow step per cell in 2D and 3D, for `preshape bench flow` (issue 34 item
//! 5): one code over the dimension, so the two differ only in the third axis. The case is a
//! ball (a circle in 2D, a sphere in 3D) of a fifth of the box's side towed through still water
//! at 0.1 m/s in a closed unit box, the solids sampled anew every step as in a run, steps at
//! CFL 0.5, the product's relaxation time and tolerances (the moving body of WaterLily.jl's
//! benchmarks, Weymouth & Font 2025). Nothing is asserted; what is measured is returned.

use super::field::{Boundaries, Layout};
use super::flow::GridFlow;
use super::immersed::{FaceSolids, Immersion, Owner, SolidSample, Solids};
use super::run3d::IMMERSION_3D;
use super::run::{relaxation_time, smoothing_half_width, WATER_VISCOSITY};
use crate::units::Real;
use std::time::{Duration, Instant};

/// One flow's timing.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FlowTiming {
    pub dimension: usize,
    /// The blend the step used (since 0.4.15).
    pub immersion: Immersion,
    pub cells: Vec<usize>,
    pub steps: usize,
    /// Wall time of the steps (s), sampling the solids included.
    pub seconds: f64,
    /// Wall nanoseconds per cell and step.
    pub ns_per_cell_step: f64,
    /// Shares of the wall time: the pressure solves, convection, the blend and the rest of the
    /// step, and sampling the solids on the faces.
    pub poisson_share: f64,
    pub convection_share: f64,
    pub blend_share: f64,
    pub sampling_share: f64,
    /// Mean preconditioned CG iterations per pressure solve.
    pub iterations_per_solve: f64,
    /// The peak resident memory the run added, per cell (bytes), where the system reports it.
    pub peak_bytes_per_cell: Option<f64>,
}

/// A ball moving along x at a constant speed.
struct Towed<const D: usize> {
    centre: [Real; D],
    radius: Real,
    speed: Real,
}

impl<const D: usize> Solids<D> for Towed<D> {
    fn sample(&self, x: [Real; D]) -> SolidSample<D> {
        let d2: Real = (0..D).map(|a| (x[a] - self.centre[a]).powi(2)).sum();
        let mut velocity = [0.0; D];
        velocity[0] = self.speed;
        SolidSample {
            distance: d2.sqrt() - self.radius,
            velocity,
            owner: Owner::Object,
        }
    }
}

/// `VmRSS` or `VmHWM` of this process (bytes), on Linux.
fn status_bytes(field: &str) -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// The towed ball on `n` cells a side in `D` dimensions over `steps` steps, blended in by
/// `immersion`.
pub fn towed_ball<const D: usize>(n: usize, steps: usize, immersion: Immersion) -> FlowTiming {
    // Peak memory from here on: Linux resets the high-water mark on writing 5 to clear_refs.
    let reset = std::fs::write("/proc/self/clear_refs", "5").is_ok();
    let before = status_bytes("VmRSS:");
    let speed = 0.1;
    let l = Layout::<D>::over([1.0; D], 1.0 / n as Real);
    let mut flow = GridFlow::<D>::new(l, Boundaries::closed(), WATER_VISCOSITY, 1000.0);
    let h = l.h[0];
    flow.relaxation_time = Some(relaxation_time(h, speed));
    let eps = smoothing_half_width(&l);
    let dt = 0.5 * h / speed;
    let (mut sampling, mut iterations) = (Duration::ZERO, 0);
    let t0 = Instant::now();
    for k in 1..=steps {
        let mut centre = [0.5; D];
        centre[0] = 0.3 + speed * k as Real * dt;
        let ball = Towed {
            centre,
            radius: 0.1,
            speed,
        };
        let ts = Instant::now();
        flow.solids = FaceSolids::sample_for(&l, &ball, eps, immersion);
        sampling += ts.elapsed();
        let report = flow.step(dt);
        iterations += report.poisson.iter().map(|p| p.iterations).sum::<usize>();
    }
    let seconds = t0.elapsed().as_secs_f64();
    let cells = l.cells();
    let t = flow.timings;
    let share = |d: Duration| d.as_secs_f64() / seconds;
    let peak = match (reset, before, status_bytes("VmHWM:")) {
        (true, Some(b), Some(p)) => Some((p - b).max(0.0) / cells as f64),
        _ => None,
    };
    FlowTiming {
        dimension: D,
        immersion,
        cells: l.n.to_vec(),
        steps,
        seconds,
        ns_per_cell_step: seconds * 1e9 / (cells * steps.max(1)) as f64,
        poisson_share: share(t.poisson),
        convection_share: share(t.convection),
        blend_share: share(t.blend),
        sampling_share: share(sampling),
        iterations_per_solve: iterations as f64 / (2 * steps.max(1)) as f64,
        peak_bytes_per_cell: peak,
    }
}

/// The towed circle on `n2` cells a side (the 2D grid's zeroth-order blend) and the towed sphere
/// on `n3` with each blend, the 3D grid's first order ([`IMMERSION_3D`]) before and after the
/// zeroth order, `steps` steps each: the first order's rows against the zeroth's between them
/// give its cost.
pub fn flow_steps(n2: usize, n3: usize, steps: usize) -> Vec<FlowTiming> {
    vec![
        towed_ball::<2>(n2, steps, Immersion::ZerothOrder),
        towed_ball::<3>(n3, steps, IMMERSION_3D),
        towed_ball::<3>(n3, steps, Immersion::ZerothOrder),
        towed_ball::<3>(n3, steps, IMMERSION_3D),
    ]
}
