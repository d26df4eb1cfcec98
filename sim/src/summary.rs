//! The method-neutral part of a result: what the history of loads on the object says (window
//! averages, per-cell loads, series, rotation and translation tendency) and the hand at the end.
//! Each method adds only what is its own: diagnostics, resolution, counts and timings.

use crate::measure::{window_average_of, History, Sampling};
use crate::result::{
    Diagnostics, EndReason, HandSummary, ParticleCounts, Resolution, Rotation, Series, SimResult,
    Tendency,
};
use crate::scene::Scene;
use crate::units::{Real, Vec2};
use std::collections::BTreeMap;

/// Net angular impulse, as a share of the cells' gross impulse, under which the rotation
/// tendency is "none". The symmetric pinch gives 1e-16; the tilted and unequal-speed pinches
/// 1.8% and 1.4% at the SPH `fast` preset; rounding-level chaos at fine resolution stays under
/// 0.5%.
const ROTATION_THRESHOLD: Real = 0.005;
/// Most points of each time series in a result.
const SERIES_POINTS: usize = 4000;

/// What a method hands over to be summarised.
pub struct RunRecord<'a> {
    pub scene: &'a Scene,
    pub history: &'a History,
    pub end_reason: EndReason,
    pub steps: u64,
    pub time: Real,
    pub wall_time_s: Real,
    pub particles: ParticleCounts,
    pub effects: Vec<String>,
    /// The method's diagnostics; `reaction_moment_z` and `moment_window_std` are filled here,
    /// and an infinite `min_dt` (no step taken) becomes 0.
    pub diagnostics: Diagnostics,
    /// The method's resolution; `moment_window_s` is filled here.
    pub resolution: Resolution,
    pub timings: BTreeMap<String, Real>,
    /// The fluid's force on the hand at the end (N/m).
    pub hand_force: Vec2,
}

/// Summarises a finished run into its result.
pub fn summarise(r: RunRecord) -> SimResult {
    let scene = r.scene;
    let window = scene.numerics.moment_window_s;
    let h = r.history;
    let (moment_z, used) = h.window_average(window, |l| l.moment);
    let fx = h.window_average(window, |l| l.force.x).0;
    let fy = h.window_average(window, |l| l.force.y).0;
    let cells = scene.object.as_ref().map_or(0, |o| o.shape.cell_count());
    let cell_moments: Vec<Real> = (0..cells)
        .map(|c| h.window_average(window, |l| l.cell_moments[c]).0)
        .collect();
    let cell_forces: Vec<[Real; 2]> = (0..cells)
        .map(|c| {
            [
                h.window_average(window, |l| l.cell_forces[c].x).0,
                h.window_average(window, |l| l.cell_forces[c].y).0,
            ]
        })
        .collect();
    let stride = h.t.len().div_ceil(SERIES_POINTS).max(1);
    let keep = |k: usize| k.is_multiple_of(stride) || k + 1 == h.t.len();
    let pick = |f: &dyn Fn(usize) -> Real| -> Vec<Real> {
        (0..h.t.len()).filter(|k| keep(*k)).map(f).collect()
    };
    let series = Series {
        t: pick(&|k| h.t[k]),
        moment_z: pick(&|k| h.loads[k].moment),
        force_x: pick(&|k| h.loads[k].force.x),
        force_y: pick(&|k| h.loads[k].force.y),
        ..Series::default()
    };
    let gross_force: Real = cell_forces.iter().map(|f| Vec2::from(*f).length()).sum();
    // The rotation tendency is the sign of the angular impulse: the spin the object would have
    // gained if it were free (eqs. 4.9-4.10), which integrates away any ringing that the
    // end-window moment keeps. It is "none" when the impulse is under ROTATION_THRESHOLD of the
    // cells' gross impulse (they cancel) or at rounding level.
    let impulse = h.angular_impulse();
    let gross_impulse = h.integral(|l| l.cell_moments.iter().map(|m| m.abs()).sum());
    let size = scene.object.as_ref().map_or(0.0, |o| o.shape.area().sqrt());
    let gross_force_impulse = h.integral(|l| l.cell_forces.iter().map(|f| f.length()).sum());
    let negligible = 1e-9 * gross_force_impulse * size;
    let rotation =
        if impulse.abs() <= ROTATION_THRESHOLD * gross_impulse || impulse.abs() <= negligible {
            Rotation::None
        } else if impulse > 0.0 {
            Rotation::Counterclockwise
        } else {
            Rotation::Clockwise
        };
    let force = Vec2::new(fx, fy);
    let translation = (force.length() > 0.05 * gross_force && gross_force > 0.0)
        .then(|| force.normalize().to_array());
    let hand = scene.hand.as_ref().map(|hd| HandSummary {
        aperture_start: hd.aperture_at(0.0),
        aperture_end: hd.aperture_at(r.time),
        joints_end_deg: hd.joints_at(r.time).map(|a| a.to_degrees()),
        force: r.hand_force.to_array(),
    });
    let mut diagnostics = r.diagnostics;
    if !diagnostics.min_dt.is_finite() {
        // No step was taken.
        diagnostics.min_dt = 0.0;
    }
    diagnostics.reaction_moment_z =
        window_average_of(&h.t, &h.reaction_moment, window, h.sampling).0;
    diagnostics.moment_window_std = h.moment_window_std(window);
    diagnostics.pressure_mean_moment_z = h.pressure_mean_moment();
    let mut resolution = r.resolution;
    resolution.moment_window_s = used;
    let end = series.t.last().copied().unwrap_or(0.0);
    let mean_moment_z = if end > 0.0 {
        match h.sampling {
            Sampling::Instants => {
                crate::measure::interval_average(&series.t, &series.moment_z, 0.0, end)
            }
            // The whole history: every step's value held over its own step.
            Sampling::StepAverages => impulse / end,
        }
    } else {
        0.0
    };
    SimResult {
        end_reason: r.end_reason,
        contact_time_s: (r.end_reason == EndReason::Contact).then_some(r.time),
        steps: r.steps,
        sim_time_s: r.time,
        wall_time_s: r.wall_time_s,
        particles: r.particles,
        effects: r.effects,
        moment_z,
        angular_impulse_z: impulse,
        mean_moment_z,
        force: force.to_array(),
        cell_moments,
        cell_forces,
        tendency: Tendency {
            rotation,
            translation,
        },
        series,
        diagnostics,
        resolution,
        timings: r.timings,
        hand,
        pose: None,
        velocity: None,
        deformation: None,
    }
}
