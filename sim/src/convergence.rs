//! The two-way convergence study: one scene run at every pair of a ladder of cell sizes and a
//! ladder of CFL numbers, so that the error in time and the error in space are measured apart,
//! and the converged value estimated by Richardson extrapolation in both, with an uncertainty.
//!
//! For each cell `h`, the mean moment over `[0, t_common]` (the interval every run covers) at
//! the three finest steps gives the observed order in time `p_t` and the value extrapolated to
//! `dt -> 0`, `M_t(h)`. Over the three finest cells, the `M_t(h)` give the observed order in
//! space `p_s` and the estimate `M_0`. Its uncertainty follows Roache's grid convergence index
//! (Roache 1998, *Verification and Validation in Computational Science and Engineering*, ch. 5):
//! `U = 1.25 |M_0 - M_t(h_finest)|` when the three values converge monotonically, and for
//! oscillating or stalled values, which no order describes, their mean with the same safety
//! factor on their range, `U = 1.25 (max - min)`: an oscillation whose amplitude decays keeps
//! the converged value inside the envelope of its last three values.
//!
//! **The third direction: where the hand falls within a cell.** The grid centres a cell on the
//! object (`grid::run`), so moving a whole scene within a cell no longer changes its run; until
//! 0.4.2 it did, by up to +-16% at 5 mm, and the study moved the whole scene. What is left is
//! where the hand falls relative to the cells: at every cell the study also runs the scene
//! with the hand alone moved along the diagonal by the given shares of a cell (`offsets`, e.g.
//! 1/4, 1/2, 3/4) and by a whole cell, at the ladder's largest CFL number. Moving the hand
//! changes the flow itself, about linearly over a cell, so each placement's value less its
//! share of the whole cell's change, `m(h, o) - o (m(h, 1) - m(h, 0))`, is the scene's value
//! as another placement gives it (the physics' curvature over a cell stays in it, which
//! overstates the placement error a little). A moved hand reaches contact earlier or later, so
//! its run is averaged up to the same time before its own contact as the unmoved run's
//! interval ends before the unmoved contact. Each cell's time-converged value is then moved by
//! those values' mean minus the unmoved run, `M_a(h) = M_t(h) + mean_k m'(h, o_k) - m(h, 0)`,
//! so that the extrapolation in space sees the scene's value averaged over its placement rather
//! than one placement's luck; the finest cell's standard error of that mean is added to `U`,
//! and a run's or a preset's error is the worst over the placements (what a user's scene,
//! wherever it lies, can get).
//! Without offsets the study is the two-way one. The extrapolation uses
//! the observed order clamped to `[1, 2]` (the method is first order at the immersed boundary and second
//! order in the bulk; an order outside that range is noise, not a rate). Every run's error, and
//! every preset's, is measured against `M_0`, with `U` beside it.

use crate::measure::{interval_average_of, Sampling};
use crate::scene::SceneSpec;
use crate::units::Real;
use crate::SimError;
use serde::Serialize;

/// One run of the study.
#[derive(Debug, Clone, Serialize)]
pub struct ConvergenceRow {
    pub spacing: Real,
    pub cfl: Real,
    /// The scene's shift along the diagonal, as a share of the cell (0: where it was given).
    pub offset: Real,
    pub cells: usize,
    pub steps: u64,
    pub wall_time_s: Real,
    pub sim_time_s: Real,
    /// Mean moment over `[0, t_common]` (N m/m).
    pub mean_moment: Real,
    /// `|mean_moment - estimate| / |estimate|`.
    pub rel_error: Real,
    /// The end-window moment (the result's `moment_z`, N m/m).
    pub moment_z: Real,
    /// `|moment_z - end_estimate| / |end_estimate|`.
    pub rel_error_end: Real,
}

/// One extrapolation: the observed order (none when the differences do not shrink) and the
/// value with its uncertainty.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Extrapolation {
    pub observed_order: Option<Real>,
    pub value: Real,
    pub uncertainty: Real,
    /// Whether the three values converged monotonically (else the range rule).
    pub monotone: bool,
}

/// How one cell's value moves with the scene's placement: the runs at the ladder's largest
/// CFL number at every offset, the unmoved one included.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Alignment {
    pub runs: usize,
    pub mean: Real,
    pub min: Real,
    pub max: Real,
    /// The unmoved run's value.
    pub unmoved: Real,
    /// Standard error of `mean`: the sample standard deviation over `sqrt(runs)` (0 for one).
    pub standard_error: Real,
}

impl Alignment {
    pub fn of(unmoved: Real, values: &[Real]) -> Alignment {
        let n = values.len();
        let mean = values.iter().sum::<Real>() / n as Real;
        let var = if n > 1 {
            values.iter().map(|v| (v - mean).powi(2)).sum::<Real>() / (n - 1) as Real
        } else {
            0.0
        };
        Alignment {
            runs: n,
            mean,
            min: values.iter().copied().fold(Real::INFINITY, Real::min),
            max: values.iter().copied().fold(Real::NEG_INFINITY, Real::max),
            unmoved,
            standard_error: (var / n as Real).sqrt(),
        }
    }

    /// Half the range over the placements, as a share of their mean.
    pub fn relative_spread(&self) -> Real {
        0.5 * (self.max - self.min) / self.mean.abs().max(1e-300)
    }
}

/// What a study's placements move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlacementMove {
    /// The hand along the diagonal, the object staying (the grid centres a cell on the
    /// object): the move changes the physics a little, which the whole cell's move measures
    /// and each placement has taken off in proportion.
    Hand,
    /// The grid under the unchanged scene (3D, since 0.4.14): the same physics on cells that
    /// fall differently, so a whole cell's shift is the same grid and there is no trend.
    Grid,
}

/// A whole study of one scene.
#[derive(Debug, Clone, Serialize)]
pub struct ConvergenceReport {
    pub scene: String,
    /// The unit of every moment in the report: N m/m in 2D, mN m in 3D.
    pub unit: &'static str,
    pub t_common: Real,
    pub rows: Vec<ConvergenceRow>,
    /// What the placements move: the hand, or the grid under the scene.
    pub placements_move: PlacementMove,
    /// The placements' sub-cell offsets (shares of a cell along the diagonal) besides 0.
    pub offsets: Vec<Real>,
    /// Per cell size: how much moving the hand by a whole cell along the diagonal changes the
    /// mean moment (N m/m), the trend taken off each placement in proportion.
    pub hand_trend: Vec<(Real, Real)>,
    /// Per cell size (coarsest first): the extrapolation in time.
    pub in_time: Vec<(Real, Extrapolation)>,
    /// Per cell size: the mean moment over the placements.
    pub alignment: Vec<(Real, Alignment)>,
    /// Over the cells' time-converged, placement-averaged values: the estimate of the converged
    /// mean moment.
    pub estimate: Extrapolation,
    /// The same for the end-window `moment_z`.
    pub end_in_time: Vec<(Real, Extrapolation)>,
    pub end_alignment: Vec<(Real, Alignment)>,
    pub end_estimate: Extrapolation,
}

/// What the study reads of one run: its size and cost, and the studied moment's history.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct StudyRun {
    /// Cells (or particles).
    pub cells: usize,
    pub steps: u64,
    pub wall_time_s: Real,
    pub sim_time_s: Real,
    /// The moment's samples and their times, and what a sample stands for.
    pub t: Vec<Real>,
    pub moment: Vec<Real>,
    pub sampling: Sampling,
    /// The moment the result reports at the end (its end window).
    pub moment_end: Real,
}

impl StudyRun {
    /// A 2D run's `moment_z`.
    pub fn of_2d(cells: usize, r: &crate::SimResult) -> StudyRun {
        StudyRun {
            cells,
            steps: r.steps,
            wall_time_s: r.wall_time_s,
            sim_time_s: r.sim_time_s,
            t: r.series.t.clone(),
            moment: r.series.moment_z.clone(),
            sampling: crate::study::sampling_of(r),
            moment_end: r.moment_z,
        }
    }
}

/// One run: cell, CFL number, offset, and what it gave.
type Run = (Real, Real, Real, StudyRun);

/// Richardson extrapolation of three values `f1, f2, f3` at parameters `h1 > h2 > h3` (a
/// constant ratio is not needed: the mean ratio is used). Values that move the same way are
/// extrapolated at their observed order held to 1-2, the uncertainty 1.25 times the distance
/// extrapolated; where the second step is not the smaller (an observed order at or below 0,
/// as the 3D cube's placement-averaged moment from 4 to 3 mm), the order is taken as 1, the
/// lowest the grid's immersed boundary converges at, so that a sequence still moving as fast
/// as it did is not given the mean of its three values (until 0.4.14 it was, with 1.25 times
/// their range, which a steady drift leaves behind). Values that turn back are not
/// extrapolated: their mean, with 1.25 times their range.
pub fn extrapolate(h: [Real; 3], f: [Real; 3]) -> Extrapolation {
    let r = ((h[0] / h[1]) * (h[1] / h[2])).sqrt();
    let (e12, e23) = (f[0] - f[1], f[1] - f[2]);
    let monotone = e12 * e23 > 0.0 && r > 1.0;
    if monotone {
        let p = (e12.abs() / e23.abs()).ln() / r.ln();
        let used = p.clamp(1.0, 2.0);
        let value = f[2] + (f[2] - f[1]) / (r.powf(used) - 1.0);
        Extrapolation {
            observed_order: Some(p),
            value,
            uncertainty: 1.25 * (value - f[2]).abs(),
            monotone: true,
        }
    } else {
        let max = f.iter().copied().fold(Real::NEG_INFINITY, Real::max);
        let min = f.iter().copied().fold(Real::INFINITY, Real::min);
        Extrapolation {
            observed_order: None,
            value: (f[0] + f[1] + f[2]) / 3.0,
            uncertainty: 1.25 * (max - min),
            monotone: false,
        }
    }
}

/// Runs `spec` (with its `preset` dropped) at every `(spacing, cfl)` pair, at least three of
/// each, and at every spacing moved by each of `offsets` (shares of a cell in `(0, 1)`, along
/// the diagonal) at the largest CFL number. `progress` hears about each run as it ends.
pub fn two_way_study(
    name: &str,
    spec: &SceneSpec,
    spacings: &[Real],
    cfls: &[Real],
    offsets: &[Real],
    progress: impl FnMut(&str),
) -> Result<ConvergenceReport, SimError> {
    let run = |dx: Real, cfl: Real, offset: Real| {
        let moved;
        let scene = if offset == 0.0 {
            spec
        } else {
            moved = crate::study::hand_translated(spec, [offset * dx, offset * dx]);
            &moved
        };
        let (cells, r) = crate::study::run_at(scene, dx, cfl)?;
        Ok(StudyRun::of_2d(cells, &r))
    };
    let placements = (offsets, PlacementMove::Hand);
    two_way_study_of(name, "N m/m", spacings, cfls, placements, run, progress)
}

/// The same study of any scene, `run(cell, cfl, offset)` running it at a cell and CFL number
/// placed `offset` of a cell along the diagonal as `moves` says (its hand moved, also by a
/// whole cell for the trend; or the grid shifted under it, which has no trend), its moments in
/// `unit`.
pub fn two_way_study_of(
    name: &str,
    unit: &'static str,
    spacings: &[Real],
    cfls: &[Real],
    (offsets, moves): (&[Real], PlacementMove),
    mut run: impl FnMut(Real, Real, Real) -> Result<StudyRun, SimError>,
    mut progress: impl FnMut(&str),
) -> Result<ConvergenceReport, SimError> {
    let ladder = |field: &str, values: &[Real]| {
        let mut v = values.to_vec();
        v.sort_by(|a, b| b.total_cmp(a));
        v.dedup();
        if v.len() < 3 || v.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
            return Err(crate::SceneError::new(
                field,
                "a two-way study needs at least three different positive values of each",
            ));
        }
        Ok(v)
    };
    let spacings = ladder("spacings", spacings)?;
    let cfls = ladder("cfls", cfls)?;
    if offsets.iter().any(|o| !(*o > 0.0 && *o < 1.0)) {
        return Err(crate::SceneError::new(
            "offsets",
            "each offset is a share of a cell strictly between 0 and 1",
        )
        .into());
    }
    let mut runs: Vec<Run> = Vec::new();
    for &dx in &spacings {
        for &cfl in &cfls {
            let r = run(dx, cfl, 0.0)?;
            progress(&format!(
                "{name}: cell {dx} cfl {cfl}: {} steps, {:.1} s wall",
                r.steps, r.wall_time_s
            ));
            runs.push((dx, cfl, 0.0, r));
        }
        // The placements, and for the hand's its whole-cell move for the trend (a whole cell's
        // grid shift is the same grid).
        let whole = if offsets.is_empty() || moves == PlacementMove::Grid {
            None
        } else {
            Some(1.0)
        };
        for &o in offsets.iter().chain(whole.iter()) {
            let r = run(dx, cfls[0], o)?;
            progress(&format!(
                "{name}: cell {dx} cfl {} placed {o} of a cell along the diagonal: {} steps, \
                 {:.1} s wall",
                cfls[0], r.steps, r.wall_time_s
            ));
            runs.push((dx, cfls[0], o, r));
        }
    }
    // The unmoved runs' common interval; a run with the hand moved (whose contact comes
    // earlier or later) is averaged up to the same time before its own contact as the unmoved
    // run at its cell and CFL number.
    let t_common = runs
        .iter()
        .filter(|(_, _, o, _)| *o == 0.0)
        .map(|(_, _, _, r)| r.sim_time_s)
        .fold(Real::INFINITY, Real::min);
    let unmoved_end = |dx: Real, cfl: Real| {
        runs.iter()
            .find(|(h, c, o, _)| *h == dx && *c == cfl && *o == 0.0)
            .map_or(t_common, |(_, _, _, r)| r.sim_time_s)
    };
    let mut means: Vec<Real> = runs
        .iter()
        .map(|(dx, cfl, _, r)| {
            let end = t_common + (r.sim_time_s - unmoved_end(*dx, *cfl));
            interval_average_of(&r.t, &r.moment, 0.0, end, r.sampling)
        })
        .collect();
    let mut ends: Vec<Real> = runs.iter().map(|(_, _, _, r)| r.moment_end).collect();
    let all: Vec<(Real, Real, Real)> = runs.iter().map(|(h, c, o, _)| (*h, *c, *o)).collect();
    let hand_trend = detrend(&all, &mut means, &mut ends, cfls[0]);
    // The whole-cell moves served the trend alone.
    let kept: Vec<bool> = runs.iter().map(|(_, _, o, _)| *o < 1.0).collect();
    let keep = |v: Vec<Real>| -> Vec<Real> {
        v.into_iter()
            .zip(&kept)
            .filter(|(_, k)| **k)
            .map(|(x, _)| x)
            .collect()
    };
    let (means, ends) = (keep(means), keep(ends));
    let runs: Vec<Run> = runs.into_iter().filter(|(_, _, o, _)| *o < 1.0).collect();
    let keys: Vec<(Real, Real, Real)> = runs.iter().map(|(h, c, o, _)| (*h, *c, *o)).collect();
    let mean = extrapolate_all(&keys, &means, &spacings, &cfls);
    let end = extrapolate_all(&keys, &ends, &spacings, &cfls);
    let rel = |m: Real, e: &Extrapolation| (m - e.value).abs() / e.value.abs().max(1e-300);
    let estimate = mean.estimate;
    let end_estimate = end.estimate;
    let rows = runs
        .iter()
        .zip(means.iter().zip(&ends))
        .map(|((dx, cfl, offset, r), (m, end))| ConvergenceRow {
            spacing: *dx,
            cfl: *cfl,
            offset: *offset,
            cells: r.cells,
            steps: r.steps,
            wall_time_s: r.wall_time_s,
            sim_time_s: r.sim_time_s,
            mean_moment: *m,
            rel_error: rel(*m, &estimate),
            moment_z: *end,
            rel_error_end: rel(*end, &end_estimate),
        })
        .collect();
    Ok(ConvergenceReport {
        scene: name.to_string(),
        unit,
        t_common,
        rows,
        placements_move: moves,
        offsets: offsets.to_vec(),
        hand_trend,
        in_time: mean.in_time,
        alignment: mean.alignment,
        estimate,
        end_in_time: end.in_time,
        end_alignment: end.alignment,
        end_estimate,
    })
}

/// Takes off each hand placement's value (at offset `o` of a cell, CFL `cfl`) the share `o` of
/// what moving the hand by a whole cell does, `v(o) - o (v(1) - v(0))`, in `means` and `ends`
/// (in the order of `runs`): what is left is the unmoved scene's value as another placement of
/// the hand within a cell gives it. Returns, per cell, the whole-cell move's change of the mean
/// moment.
fn detrend(
    runs: &[(Real, Real, Real)],
    means: &mut [Real],
    ends: &mut [Real],
    cfl: Real,
) -> Vec<(Real, Real)> {
    let find = |dx: Real, o: Real| {
        runs.iter()
            .position(|(h, c, off)| *h == dx && *c == cfl && *off == o)
    };
    let mut trend = Vec::new();
    let mut cells: Vec<Real> = runs.iter().map(|(h, _, _)| *h).collect();
    cells.dedup();
    for dx in cells {
        let (Some(k0), Some(k1)) = (find(dx, 0.0), find(dx, 1.0)) else {
            continue;
        };
        let (dm, de) = (means[k1] - means[k0], ends[k1] - ends[k0]);
        trend.push((dx, dm));
        for (k, (h, c, o)) in runs.iter().enumerate() {
            if *h == dx && *c == cfl && *o > 0.0 && *o < 1.0 {
                means[k] -= o * dm;
                ends[k] -= o * de;
            }
        }
    }
    trend
}

/// The extrapolations of one quantity.
struct Extrapolated {
    in_time: Vec<(Real, Extrapolation)>,
    alignment: Vec<(Real, Alignment)>,
    estimate: Extrapolation,
}

/// The extrapolations of one quantity (`values`, in the order of `runs`): per cell to
/// `dt -> 0` over the three finest steps of the unmoved scene, moved by the placements' mean
/// minus the unmoved run, then over the three finest cells to `h -> 0`, the finest cell's
/// uncertainty in time and standard error over the placements added to the estimate's.
fn extrapolate_all(
    runs: &[(Real, Real, Real)],
    values: &[Real],
    spacings: &[Real],
    cfls: &[Real],
) -> Extrapolated {
    let at = |dx: Real, cfl: Real, offset: Real| {
        runs.iter()
            .zip(values)
            .find(|((h, c, o), _)| *h == dx && *c == cfl && *o == offset)
            .map(|(_, m)| *m)
            .unwrap_or(Real::NAN)
    };
    let n = cfls.len();
    let in_time: Vec<(Real, Extrapolation)> = spacings
        .iter()
        .map(|&dx| {
            let c = [cfls[n - 3], cfls[n - 2], cfls[n - 1]];
            (dx, extrapolate(c, c.map(|c| at(dx, c, 0.0))))
        })
        .collect();
    let alignment: Vec<(Real, Alignment)> = spacings
        .iter()
        .map(|&dx| {
            let placed: Vec<Real> = runs
                .iter()
                .zip(values)
                .filter(|((h, c, _), _)| *h == dx && *c == cfls[0])
                .map(|(_, m)| *m)
                .collect();
            (dx, Alignment::of(at(dx, cfls[0], 0.0), &placed))
        })
        .collect();
    let aligned: Vec<Real> = in_time
        .iter()
        .zip(&alignment)
        .map(|((_, t), (_, a))| t.value + a.mean - a.unmoved)
        .collect();
    let k = spacings.len();
    let finest = [k - 3, k - 2, k - 1];
    let mut estimate = extrapolate(finest.map(|i| spacings[i]), finest.map(|i| aligned[i]));
    estimate.uncertainty += in_time[k - 1].1.uncertainty + alignment[k - 1].1.standard_error;
    Extrapolated {
        in_time,
        alignment,
        estimate,
    }
}

impl ConvergenceReport {
    /// The runs at `(spacing, cfl)`: the unmoved scene first, then its placements, if any.
    fn rows_at(&self, spacing: Real, cfl: Real) -> impl Iterator<Item = &ConvergenceRow> {
        self.rows
            .iter()
            .filter(move |r| (r.spacing - spacing).abs() < 1e-12 && (r.cfl - cfl).abs() < 1e-12)
    }

    /// The unmoved scene's run at `(spacing, cfl)`, if the study has it.
    pub fn row_at(&self, spacing: Real, cfl: Real) -> Option<&ConvergenceRow> {
        self.rows_at(spacing, cfl).find(|r| r.offset == 0.0)
    }

    /// The largest relative error over the placements run at `(spacing, cfl)` against the
    /// estimate, and the estimate's relative uncertainty.
    pub fn error_at(&self, spacing: Real, cfl: Real) -> Option<(Real, Real)> {
        self.rows_at(spacing, cfl)
            .map(|r| r.rel_error)
            .reduce(Real::max)
            .map(|e| (e, relative_uncertainty(&self.estimate)))
    }

    /// The same for the end-window `moment_z`.
    pub fn end_error_at(&self, spacing: Real, cfl: Real) -> Option<(Real, Real)> {
        self.rows_at(spacing, cfl)
            .map(|r| r.rel_error_end)
            .reduce(Real::max)
            .map(|e| (e, relative_uncertainty(&self.end_estimate)))
    }

    pub fn to_markdown(&self) -> String {
        let mut cfls: Vec<Real> = self.rows.iter().map(|r| r.cfl).collect();
        cfls.sort_by(|a, b| b.total_cmp(a));
        cfls.dedup();
        let placed = !self.offsets.is_empty();
        let mut md = format!(
            "### {}\n\nMean moment ({}) over [0, {:.4}] s, the interval every unmoved run \
             covers (a placement: up to the same time before its own contact); in \
             brackets the error against the estimate, then the wall time.{}\n\n| cell (m) |",
            self.scene,
            self.unit,
            self.t_common,
            if placed {
                let offsets = self
                    .offsets
                    .iter()
                    .map(|o| o.to_string())
                    .collect::<Vec<_>>()
                    .join(", ");
                match self.placements_move {
                    PlacementMove::Hand => format!(
                        " Placements: the hand also moved by {offsets} of a cell along the \
                         diagonal (the grid centres a cell on the object) at CFL {}, each less \
                         that share of what a whole cell's move does (the move's own physics, \
                         in the last column's brackets); their mean, half their range, and the \
                         worst placement's error.",
                        cfls[0]
                    ),
                    PlacementMove::Grid => format!(
                        " Placements: the same scene also run on grids shifted under it by \
                         {offsets} of a cell along the diagonal at CFL {} (the object and the \
                         hand where they are: the same physics, so nothing is taken off); their \
                         mean, half their range, and the worst placement's error.",
                        cfls[0]
                    ),
                }
            } else {
                String::new()
            }
        );
        for c in &cfls {
            md += &format!(" CFL {c} |");
        }
        md += " dt -> 0 | order in time |";
        if placed {
            md += " placements |";
        }
        md += "\n|---|";
        md += &"---|".repeat(cfls.len() + 2 + usize::from(placed));
        md += "\n";
        for ((dx, t), (_, a)) in self.in_time.iter().zip(&self.alignment) {
            md += &format!("| {dx} |");
            for c in &cfls {
                match self.row_at(*dx, *c) {
                    Some(r) => {
                        md += &format!(
                            " {:.4} ({:.1}%, {:.2} s) |",
                            r.mean_moment,
                            100.0 * r.rel_error,
                            r.wall_time_s
                        )
                    }
                    None => md += " |",
                }
            }
            md += &format!(
                " {:.4} +- {:.4} | {} |",
                t.value,
                t.uncertainty,
                order(t.observed_order)
            );
            if placed {
                let worst = self.error_at(*dx, cfls[0]).map_or(Real::NAN, |(e, _)| e);
                let trend = self
                    .hand_trend
                    .iter()
                    .find(|(h, _)| h == dx)
                    .map_or(String::new(), |(_, t)| format!("; a whole cell {t:+.4}"));
                md += &format!(
                    " {:.4} (+- {:.1}%, worst {:.1}%{trend}) |",
                    a.mean,
                    100.0 * a.relative_spread(),
                    100.0 * worst,
                );
            }
            md += "\n";
        }
        let e = &self.estimate;
        md += &format!(
            "\nEstimate of the converged mean moment: **{:.4} +- {:.4} {}** ({:.1}%), {} over \
             the three finest cells' dt -> 0 values{}; observed order in space {}.\n",
            e.value,
            e.uncertainty,
            self.unit,
            100.0 * e.uncertainty / e.value.abs().max(1e-300),
            if e.monotone {
                "Richardson extrapolation (the observed order held to 1-2; uncertainty 1.25 x the extrapolated distance, plus the finest cell's in time)"
            } else {
                "not monotone (turning back): their mean (uncertainty 1.25 x their range, plus the finest cell's in time)"
            },
            if placed {
                " moved by the placements' mean (plus the finest cell's standard error over them)"
            } else {
                ""
            },
            order(e.observed_order)
        );
        let e = &self.end_estimate;
        md += &format!(
            "The end-window moment, extrapolated the same way: {:.4} +- {:.4} {} ({:.1}%), \
             observed order in space {}.\n",
            e.value,
            e.uncertainty,
            self.unit,
            100.0 * relative_uncertainty(e),
            order(e.observed_order)
        );
        md
    }

    pub fn to_csv(&self) -> String {
        let mut csv = String::from(
            "scene,spacing,cfl,offset,cells,steps,wall_time_s,sim_time_s,mean_moment,rel_error,moment_z,rel_error_end\n",
        );
        for r in &self.rows {
            csv += &format!(
                "{},{},{},{},{},{},{},{},{},{},{},{}\n",
                self.scene,
                r.spacing,
                r.cfl,
                r.offset,
                r.cells,
                r.steps,
                r.wall_time_s,
                r.sim_time_s,
                r.mean_moment,
                r.rel_error,
                r.moment_z,
                r.rel_error_end
            );
        }
        csv
    }
}

/// An extrapolation's uncertainty as a share of its value.
pub fn relative_uncertainty(e: &Extrapolation) -> Real {
    e.uncertainty / e.value.abs().max(1e-300)
}

fn order(p: Option<Real>) -> String {
    p.map_or("none (not monotone)".to_string(), |p| format!("{p:.2}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A value converging at second order is extrapolated to its limit, one drifting with
    /// growing steps at first order; an oscillating one gets its mean and 1.25 times its range.
    #[test]
    fn richardson_finds_the_limit_and_says_when_it_cannot() {
        let f = |h: Real| 2.0 + 0.5 * h * h;
        let e = extrapolate([0.4, 0.2, 0.1], [f(0.4), f(0.2), f(0.1)]);
        assert!(e.monotone);
        assert!((e.observed_order.expect("order") - 2.0).abs() < 1e-9);
        assert!((e.value - 2.0).abs() < 1e-12, "{e:?}");
        // First order: the estimate is exact, the uncertainty 1.25 times the distance.
        let g = |h: Real| 1.0 - 0.3 * h;
        let e = extrapolate([0.4, 0.2, 0.1], [g(0.4), g(0.2), g(0.1)]);
        assert!((e.value - 1.0).abs() < 1e-12 && (e.uncertainty - 1.25 * 0.03).abs() < 1e-12);
        // Steps that grow (order below 0) are extrapolated at first order, not averaged.
        let e = extrapolate([0.4, 0.2, 0.1], [1.0, 0.99, 0.97]);
        assert!(
            e.monotone && e.observed_order.expect("order") < 0.0,
            "{e:?}"
        );
        assert!((e.value - 0.95).abs() < 1e-12 && (e.uncertainty - 1.25 * 0.02).abs() < 1e-12);
        let o = extrapolate([0.4, 0.2, 0.1], [1.0, 1.2, 0.9]);
        assert!(!o.monotone && o.observed_order.is_none());
        assert!((o.value - 31.0 / 30.0).abs() < 1e-12 && (o.uncertainty - 0.375).abs() < 1e-12);
    }

    /// Moving the hand changes the flow itself, linearly over a cell, besides where it falls in
    /// one: taking off each placement's share of the whole-cell move leaves the unmoved value
    /// plus the placement's own error, and the trend is reported per cell.
    #[test]
    fn the_hand_placements_lose_the_trend_of_the_move_itself() {
        let placement_error = |o: Real| 0.01 * (2.0 * PI * o).sin();
        let physics = |o: Real| 1.0 - 0.3 * o;
        let keys = [
            (0.01, 0.5, 0.0),
            (0.01, 0.25, 0.0),
            (0.01, 0.5, 0.25),
            (0.01, 0.5, 0.5),
            (0.01, 0.5, 1.0),
        ];
        let mut means: Vec<Real> = keys
            .iter()
            .map(|(_, _, o)| physics(*o) + placement_error(*o))
            .collect();
        let mut ends = means.iter().map(|m| 2.0 * m).collect::<Vec<_>>();
        let trend = detrend(&keys, &mut means, &mut ends, 0.5);
        assert_eq!(trend.len(), 1);
        assert!((trend[0].1 + 0.3).abs() < 1e-12, "{trend:?}");
        for (k, (_, c, o)) in keys.iter().enumerate() {
            let want = if *o > 0.0 && *o < 1.0 {
                1.0 + placement_error(*o)
            } else {
                physics(*o) + placement_error(*o)
            };
            assert!((means[k] - want).abs() < 1e-12, "{c} {o}: {}", means[k]);
            assert!((ends[k] - 2.0 * want).abs() < 1e-12, "{c} {o}: {}", ends[k]);
        }
    }

    /// A value with first-order errors in space and in time and a placement error that averages
    /// out over a cell: the placements' mean removes it, and the estimate finds the limit;
    /// without the correction the unmoved placement's error stays in the estimate.
    #[test]
    fn the_placements_average_out_the_error_of_where_a_scene_falls_in_a_cell() {
        let (spacings, cfls, offsets) =
            ([0.01, 0.005, 0.0025], [0.5, 0.25, 0.125], [0.25, 0.5, 0.75]);
        // Where an object at 0.4567 m falls within a cell changes with the cell.
        let phase = |h: Real| (0.4567 / h).fract();
        let f = |h: Real, c: Real, o: Real| {
            1.0 + 10.0 * h + 0.02 * c * h / 0.01 + 30.0 * h * (2.0 * PI * (o + phase(h))).sin()
        };
        let mut keys = Vec::new();
        for h in spacings {
            for c in cfls {
                keys.push((h, c, 0.0));
            }
            for o in offsets {
                keys.push((h, cfls[0], o));
            }
        }
        let values: Vec<Real> = keys.iter().map(|(h, c, o)| f(*h, *c, *o)).collect();
        let e = extrapolate_all(&keys, &values, &spacings, &cfls);
        assert!((e.estimate.value - 1.0).abs() < 1e-9, "{:?}", e.estimate);
        let (_, a) = e.alignment[0];
        assert_eq!(a.runs, 4);
        assert!((a.unmoved - f(0.01, 0.5, 0.0)).abs() < 1e-15);
        let sines = [0.0, 0.25, 0.5, 0.75].map(|o| (2.0 * PI * (o + phase(0.01))).sin());
        let range = sines.iter().copied().fold(Real::NEG_INFINITY, Real::max)
            - sines.iter().copied().fold(Real::INFINITY, Real::min);
        assert!(
            (a.relative_spread() - 0.15 * range / a.mean).abs() < 1e-9,
            "{a:?}"
        );
        let unmoved: Vec<(Real, Real, Real)> =
            keys.iter().copied().filter(|k| k.2 == 0.0).collect();
        let unmoved_values: Vec<Real> = unmoved.iter().map(|(h, c, o)| f(*h, *c, *o)).collect();
        let plain = extrapolate_all(&unmoved, &unmoved_values, &spacings, &cfls);
        assert!(
            (plain.estimate.value - 1.0).abs() > 1e-3,
            "{:?}",
            plain.estimate
        );
    }

    /// A ladder with fewer than three different values is refused naming it, before any run.
    #[test]
    fn a_short_ladder_is_refused_by_name() {
        let spec = crate::scene::parse_spec(crate::scene::EXAMPLE_SCENE_JSON).expect("example");
        let e = two_way_study(
            "x",
            &spec,
            &[0.01, 0.01, 0.007],
            &[0.5, 0.25, 0.125],
            &[],
            |_| {},
        )
        .expect_err("two spacings");
        assert!(
            matches!(&e, SimError::Scene(s) if s.field == "spacings"),
            "{e}"
        );
        let e = two_way_study(
            "x",
            &spec,
            &[0.01, 0.007, 0.005],
            &[0.5, -1.0, 0.25],
            &[],
            |_| {},
        )
        .expect_err("a negative CFL");
        assert!(matches!(&e, SimError::Scene(s) if s.field == "cfls"), "{e}");
        let e = two_way_study(
            "x",
            &spec,
            &[0.01, 0.007, 0.005],
            &[0.5, 0.25, 0.125],
            &[0.5, 1.0],
            |_| {},
        )
        .expect_err("a whole cell");
        assert!(
            matches!(&e, SimError::Scene(s) if s.field == "offsets"),
            "{e}"
        );
    }
}
