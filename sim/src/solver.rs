//! The one interface every fluid method sits behind: datasets, controller, service and command
//! line start a run with [`crate::start`], step or run it, and read its result, pictures and
//! frames through [`Solver`], never asking which method it is (`numerics.method` decides in
//! `start`). This module knows no method; the methods implement it.

use crate::error::{Instability, SimError};
use crate::result::{EndReason, SimResult};
use crate::scene::Scene;
use crate::units::{Real, Vec2};
use std::time::{Duration, Instant};

/// What a point of a picture shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointKind {
    Fluid,
    Wall,
    Object,
    Hand,
}

/// The state at one instant as points to draw: particles for SPH, cell centres for the grid.
#[derive(Debug, Clone)]
pub struct Snapshot {
    pub time: Real,
    /// Particle spacing or cell size (m): the size of a point.
    pub spacing: Real,
    /// Draw points as squares filling their cell (a grid) rather than discs (particles).
    pub cells: bool,
    pub position: Vec<Vec2>,
    pub velocity: Vec<Vec2>,
    /// Gauge pressure (Pa); 0 in solids.
    pub pressure: Vec<Real>,
    pub kind: Vec<PointKind>,
}

/// A running simulation of one scene, whatever its method.
pub trait Solver {
    /// Advances one time step.
    fn step(&mut self) -> Result<(), Instability>;
    /// Simulated time (s).
    fn time(&self) -> Real;
    /// Why the run is over, or `None` while it goes on.
    fn end_reason(&self) -> Option<EndReason>;
    fn scene(&self) -> &Scene;
    /// When the run should end (contact predicted from the hand's kinematics, or the duration).
    fn predicted_end_time(&self) -> Real;
    /// The result so far, `wall` being the wall time the run took.
    fn result(&self, wall: Duration) -> SimResult;
    /// The state now, as points to draw.
    fn snapshot(&self) -> Snapshot;
    /// Writes the state now as a legacy-VTK file ParaView opens.
    fn write_vtk(&self, w: &mut dyn std::io::Write) -> std::io::Result<()>;
    /// Degrees of freedom: particles (SPH) or grid cells (grid).
    fn size(&self) -> usize;
}

impl dyn Solver + '_ {
    /// Steps until contact or `duration_s`, calling `observe` after every step. A run whose
    /// numbers stop being physical ends there with the result of the steps before
    /// ([`SimResult::ended_unstable`]); only when even those hold a non-finite number is it
    /// [`SimError::Unstable`].
    pub fn run(&mut self, mut observe: impl FnMut(&dyn Solver)) -> Result<SimResult, SimError> {
        let start = Instant::now();
        while self.end_reason().is_none() {
            if let Err(i) = self.step() {
                return self.result(start.elapsed()).ended_unstable(i);
            }
            observe(self);
        }
        Ok(self.result(start.elapsed()))
    }

    /// Like `run`, but asks `stop` before every step and ends with
    /// [`SimError::Stopped`] when it gives a reason (a deadline passed, a job was cancelled).
    pub fn run_or_stop(
        &mut self,
        stop: &dyn Fn() -> Option<String>,
    ) -> Result<SimResult, SimError> {
        let start = Instant::now();
        while self.end_reason().is_none() {
            if let Some(reason) = stop() {
                return Err(SimError::Stopped {
                    time_s: self.time(),
                    reason,
                });
            }
            if let Err(i) = self.step() {
                return self.result(start.elapsed()).ended_unstable(i);
            }
        }
        Ok(self.result(start.elapsed()))
    }
}
