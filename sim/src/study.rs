//! The accuracy study: one scene run at a ladder of spacings (and of time-step safety factors),
//! each run's wall time against the error of its moment relative to the finest run, with the
//! observed order of convergence and a Richardson extrapolation (contract section 4, issue 4).
//!
//! Runs at different spacings end at different times (contact is "within one spacing"), so
//! besides the end-window `moment_z` the study compares the mean moment and the angular impulse
//! over the interval every run covers, `[0, t_common]`.

use crate::measure::{interval_average_of, Sampling};
use crate::scene::{Scene, SceneSpec};
use crate::units::Real;
use crate::SimError;
use serde::Serialize;

/// How the series of a method (as `resolution.method` names it) sample the loads: the grid's
/// are step averages, SPH's instants.
pub fn sampling_for(method: &str) -> Sampling {
    if method == crate::scene::Method::Grid.result_name() {
        Sampling::StepAverages
    } else {
        Sampling::Instants
    }
}

/// How a result's series sample the loads.
pub fn sampling_of(r: &crate::result::SimResult) -> Sampling {
    sampling_for(&r.resolution.method)
}

/// One run of the study.
#[derive(Debug, Clone, Serialize)]
pub struct StudyRow {
    /// `sph` or `grid`.
    pub method: String,
    pub spacing: Real,
    pub cfl: Real,
    /// Degrees of freedom: particles (SPH) or grid cells (grid).
    pub particles: usize,
    pub steps: u64,
    pub wall_time_s: Real,
    pub sim_time_s: Real,
    /// End-of-run window average (the result's `moment_z`).
    pub moment_z: Real,
    pub angular_impulse_z: Real,
    /// Mean moment over `[0, t_common]`.
    pub mean_moment: Real,
    /// Angular impulse over `[0, t_common]`.
    pub impulse_common: Real,
    /// `|moment_z - finest| / |finest|`.
    pub rel_error: Real,
    /// The same for `mean_moment`.
    pub rel_error_mean: Real,
    /// The same for `impulse_common`.
    pub rel_error_impulse: Real,
}

#[derive(Debug, Clone, Serialize)]
pub struct StudyReport {
    pub rows: Vec<StudyRow>,
    pub t_common: Real,
    /// Observed order of convergence of `mean_moment` from the three finest spacings.
    pub observed_order: Option<Real>,
    /// Richardson extrapolation of `mean_moment` to zero spacing.
    pub richardson_mean_moment: Option<Real>,
    /// Each run's time series, in row order (for comparisons; not serialised).
    #[serde(skip)]
    pub series: Vec<crate::result::Series>,
}

/// Runs `spec` with its preset dropped at spacing `dx` and CFL number `cfl`: the run's size
/// (particles or cells) and its result.
pub fn run_at(
    spec: &SceneSpec,
    dx: Real,
    cfl: Real,
) -> Result<(usize, crate::SimResult), SimError> {
    let mut s = spec.clone();
    s.preset = None;
    s.fluid.spacing = dx;
    s.numerics.cfl = Some(cfl);
    let mut sim = crate::start(Scene::check(&s)?)?;
    let size = sim.size();
    Ok((size, sim.run(|_| {})?))
}

/// Runs the 3D scene `spec` on the grid at cell `dx` and CFL number `cfl`, its hand (the palm,
/// and so every finger) moved by `hand_offset` of a cell along the diagonal (1, 1, 1).
pub fn run_3d_at(
    spec: &crate::scene::Scene3dSpec,
    dx: Real,
    cfl: Real,
    hand_offset: Real,
) -> Result<crate::Grid3dResult, SimError> {
    let mut s = spec_3d_at(spec, dx, cfl);
    if let Some(h) = s.hand.as_mut() {
        h.palm.position = h.palm.position.map(|p| p + hand_offset * dx);
    }
    crate::simulate_3d(&crate::scene::Scene3d::check(&s)?)
}

/// Runs the 3D scene `spec` unchanged at cell `dx` and CFL number `cfl` on a grid shifted under
/// it by `grid_shift` of a cell along x, y and z: the same physics, falling differently on the
/// cells (the hand and the object keep their places in the tank).
pub fn run_3d_on_shifted_grid(
    spec: &crate::scene::Scene3dSpec,
    dx: Real,
    cfl: Real,
    grid_shift: [Real; 3],
) -> Result<crate::Grid3dResult, SimError> {
    let mut scene = crate::scene::Scene3d::check(&spec_3d_at(spec, dx, cfl))?;
    scene.grid_shift = grid_shift;
    crate::simulate_3d(&scene)
}

/// `spec` at cell `dx` and CFL number `cfl`.
fn spec_3d_at(spec: &crate::scene::Scene3dSpec, dx: Real, cfl: Real) -> crate::scene::Scene3dSpec {
    let mut s = spec.clone();
    s.fluid.spacing = dx;
    s.numerics.cfl = Some(cfl);
    s
}

/// What the two-way study reads of a 3D run: the moment's component about `axis` (0, 1, 2 for
/// x, y, z) in mN m, step by step (each step's value held over it, as in 2D), its end the last
/// step's.
pub fn study_run_of_3d(r: &crate::Grid3dResult, axis: usize) -> crate::convergence::StudyRun {
    let t = std::iter::once(0.0)
        .chain(r.history.iter().map(|s| s.time_s))
        .collect();
    let milli = |s: &crate::Loads3dSample| 1e3 * s.moment[axis];
    let first = r.history.first().map_or(0.0, milli);
    let moment = std::iter::once(first)
        .chain(r.history.iter().map(milli))
        .collect();
    crate::convergence::StudyRun {
        cells: r.cells.iter().product(),
        steps: r.steps as u64,
        wall_time_s: r.wall_time_s,
        sim_time_s: r.sim_time_s,
        t,
        moment,
        sampling: Sampling::StepAverages,
        moment_end: 1e3 * r.moment[axis],
    }
}

/// `spec` with its contents (the object, the hand and any fluid region) moved by `by` (m)
/// inside the same tank: at a sub-cell `by` the same scene falls differently on the grid.
pub fn translated(spec: &SceneSpec, by: [Real; 2]) -> SceneSpec {
    let mut s = hand_translated(spec, by);
    if let Some(o) = s.object.as_mut() {
        shift(&mut o.center, by);
    }
    if let Some(r) = s.fluid.region.as_mut() {
        *r = [r[0] + by[0], r[1] + by[1], r[2] + by[0], r[3] + by[1]];
    }
    s
}

/// `spec` with its hand (the palm, and so every link) moved by `by` (m); the object, the fluid
/// and the tank stay.
pub fn hand_translated(spec: &SceneSpec, by: [Real; 2]) -> SceneSpec {
    let mut s = spec.clone();
    if let Some(h) = s.hand.as_mut() {
        shift(&mut h.palm.position, by);
    }
    s
}

/// Moves a point by `by`.
fn shift(p: &mut [Real; 2], by: [Real; 2]) {
    p[0] += by[0];
    p[1] += by[1];
}

/// Runs `spec` at every spacing of `spacings` (with its own CFL) and at every CFL of `cfls`
/// (at `cfl_spacing`); `progress` hears about each run as it finishes.
pub fn accuracy_study(
    spec: &SceneSpec,
    spacings: &[Real],
    cfls: &[Real],
    cfl_spacing: Real,
    mut progress: impl FnMut(&str),
) -> Result<StudyReport, SimError> {
    let mut runs = Vec::new();
    let mut configs: Vec<(Real, Real)> = spacings
        .iter()
        .map(|dx| (*dx, spec.numerics.cfl()))
        .collect();
    configs.extend(cfls.iter().map(|c| (cfl_spacing, *c)));
    for (dx, cfl) in configs {
        let (particles, r) = run_at(spec, dx, cfl)?;
        progress(&format!(
            "spacing {dx} cfl {cfl}: {:.1} s wall",
            r.wall_time_s
        ));
        runs.push((dx, cfl, particles, r));
    }
    let t_common = runs
        .iter()
        .map(|(_, _, _, r)| r.sim_time_s)
        .fold(Real::INFINITY, Real::min);
    let summary: Vec<(Real, Real)> = runs
        .iter()
        .map(|(_, _, _, r)| {
            let s = &r.series;
            let mean = interval_average_of(&s.t, &s.moment_z, 0.0, t_common, sampling_of(r));
            (mean, mean * t_common)
        })
        .collect();
    // The reference is the finest spacing at the default CFL.
    let finest = (0..spacings.len())
        .min_by(|a, b| spacings[*a].total_cmp(&spacings[*b]))
        .unwrap_or(0);
    let reference = (&runs[finest].3, summary[finest]);
    let rel = |x: Real, r: Real| {
        if r != 0.0 {
            (x - r).abs() / r.abs()
        } else {
            (x - r).abs()
        }
    };
    let rows = runs
        .iter()
        .zip(&summary)
        .map(|((dx, cfl, n, r), (mean, imp))| StudyRow {
            method: spec.numerics.method.name().to_string(),
            spacing: *dx,
            cfl: *cfl,
            particles: *n,
            steps: r.steps,
            wall_time_s: r.wall_time_s,
            sim_time_s: r.sim_time_s,
            moment_z: r.moment_z,
            angular_impulse_z: r.angular_impulse_z,
            mean_moment: *mean,
            impulse_common: *imp,
            rel_error: rel(r.moment_z, reference.0.moment_z),
            rel_error_mean: rel(*mean, reference.1 .0),
            rel_error_impulse: rel(*imp, reference.1 .1),
        })
        .collect::<Vec<_>>();
    let (observed_order, richardson_mean_moment) = richardson(spacings, &summary[..spacings.len()]);
    Ok(StudyReport {
        rows,
        t_common,
        observed_order,
        richardson_mean_moment,
        series: runs.iter().map(|(_, _, _, r)| r.series.clone()).collect(),
    })
}

/// Observed order `p = ln(|e_12| / |e_23|) / ln(r)` from the three finest spacings (mean
/// spacing ratio `r`) and the extrapolation `M_3 + (M_3 - M_2) / (r^p - 1)`; `None` when the
/// differences do not shrink.
fn richardson(spacings: &[Real], summary: &[(Real, Real)]) -> (Option<Real>, Option<Real>) {
    let mut idx: Vec<usize> = (0..spacings.len()).collect();
    idx.sort_by(|a, b| spacings[*b].total_cmp(&spacings[*a]));
    if idx.len() < 3 {
        return (None, None);
    }
    let k = &idx[idx.len() - 3..];
    let (h1, h2, h3) = (spacings[k[0]], spacings[k[1]], spacings[k[2]]);
    let (m1, m2, m3) = (summary[k[0]].0, summary[k[1]].0, summary[k[2]].0);
    let r = ((h1 / h2) * (h2 / h3)).sqrt();
    let (e12, e23) = ((m1 - m2).abs(), (m2 - m3).abs());
    if e23 <= 0.0 || e12 <= e23 || r <= 1.0 {
        return (None, None);
    }
    let p = (e12 / e23).ln() / r.ln();
    (Some(p), Some(m3 + (m3 - m2) / (r.powf(p) - 1.0)))
}

const CSV_HEADER: &str = "method,spacing,cfl,particles,steps,wall_time_s,sim_time_s,moment_z,angular_impulse_z,mean_moment,impulse_common,rel_error,rel_error_mean,rel_error_impulse\n";

/// Both methods' studies of one scene side by side, every run measured against one reference:
/// the finest run of the `reference` study (the converged method).
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub studies: Vec<StudyReport>,
    /// Index of the study whose finest run is the reference.
    pub reference: usize,
    /// Interval every run of every study covers (s).
    pub t_common: Real,
    /// `(method, spacing, wall_time_s, mean moment over [0, t_common], its relative error
    /// against the reference, moment_z, its relative error)`.
    pub rows: Vec<ComparisonRow>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ComparisonRow {
    pub method: String,
    pub spacing: Real,
    pub cfl: Real,
    /// Whether the run is on its study's spacing ladder (else it varies the CFL).
    pub ladder: bool,
    pub wall_time_s: Real,
    pub mean_moment: Real,
    pub rel_error_mean: Real,
    pub moment_z: Real,
    pub rel_error: Real,
}

impl Comparison {
    /// Compares `studies` (each with its runs' series) against the finest run of
    /// `studies[reference]`.
    pub fn new(studies: Vec<StudyReport>, reference: usize) -> Comparison {
        let t_common = studies
            .iter()
            .map(|s| s.t_common)
            .fold(Real::INFINITY, Real::min);
        let finest = |s: &StudyReport| {
            (0..s.rows.len())
                .filter(|k| s.rows[*k].cfl == s.rows[0].cfl)
                .min_by(|a, b| s.rows[*a].spacing.total_cmp(&s.rows[*b].spacing))
                .unwrap_or(0)
        };
        let kref = finest(&studies[reference]);
        let sampling = |s: &StudyReport| {
            s.rows
                .first()
                .map_or(Sampling::Instants, |r| sampling_for(&r.method))
        };
        let mean_of = |sr: &crate::result::Series, how: Sampling| {
            interval_average_of(&sr.t, &sr.moment_z, 0.0, t_common, how)
        };
        let ref_mean = mean_of(
            &studies[reference].series[kref],
            sampling(&studies[reference]),
        );
        let ref_end = studies[reference].rows[kref].moment_z;
        let rel = |x: Real, r: Real| (x - r).abs() / r.abs().max(1e-300);
        let mut rows = Vec::new();
        for s in &studies {
            for (r, sr) in s.rows.iter().zip(&s.series) {
                let mean = mean_of(sr, sampling(s));
                rows.push(ComparisonRow {
                    method: r.method.clone(),
                    spacing: r.spacing,
                    cfl: r.cfl,
                    ladder: r.cfl == s.rows[0].cfl,
                    wall_time_s: r.wall_time_s,
                    mean_moment: mean,
                    rel_error_mean: rel(mean, ref_mean),
                    moment_z: r.moment_z,
                    rel_error: rel(r.moment_z, ref_end),
                });
            }
        }
        Comparison {
            studies,
            reference,
            t_common,
            rows,
        }
    }

    /// Every run of every study, one CSV (the columns of [`StudyReport::to_csv`]).
    pub fn to_csv(&self) -> String {
        let mut s = String::from(CSV_HEADER);
        for st in &self.studies {
            st.csv_rows(&mut s);
        }
        s
    }

    /// A Markdown table against the common reference.
    pub fn to_markdown(&self) -> String {
        let reference = &self.studies[self.reference];
        let mut s = format!(
            "Reference: the finest `{}` run. Mean moment over [0, {:.4}] s (the interval every run covers).\n\n| method | spacing (m) | CFL | wall (s) | mean moment (N m/m) | rel. error | moment_z (N m/m) | rel. error |\n|---|---|---|---|---|---|---|---|\n",
            reference.rows.first().map_or("", |r| r.method.as_str()),
            self.t_common
        );
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {} | {} | {:.2} | {:.5} | {:.1}% | {:.4} | {:.1}% |\n",
                r.method,
                r.spacing,
                r.cfl,
                r.wall_time_s,
                r.mean_moment,
                100.0 * r.rel_error_mean,
                r.moment_z,
                100.0 * r.rel_error
            ));
        }
        s
    }
}

impl StudyReport {
    /// CSV with one row per run.
    pub fn to_csv(&self) -> String {
        let mut s = String::from(CSV_HEADER);
        self.csv_rows(&mut s);
        s
    }

    fn csv_rows(&self, s: &mut String) {
        for r in &self.rows {
            s.push_str(&format!(
                "{},{},{},{},{},{:.4},{:.5},{:.6e},{:.6e},{:.6e},{:.6e},{:.4},{:.4},{:.4}\n",
                r.method,
                r.spacing,
                r.cfl,
                r.particles,
                r.steps,
                r.wall_time_s,
                r.sim_time_s,
                r.moment_z,
                r.angular_impulse_z,
                r.mean_moment,
                r.impulse_common,
                r.rel_error,
                r.rel_error_mean,
                r.rel_error_impulse
            ));
        }
    }

    /// A Markdown table with the summary lines.
    pub fn to_markdown(&self) -> String {
        let mut s = String::from(
            "| spacing (m) | CFL | particles | steps | wall (s) | moment_z (N m/m) | rel. error | mean moment | rel. error | impulse to t_common | rel. error |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {} | {} | {} | {:.2} | {:.4} | {:.1}% | {:.4} | {:.1}% | {:.3e} | {:.1}% |\n",
                r.spacing,
                r.cfl,
                r.particles,
                r.steps,
                r.wall_time_s,
                r.moment_z,
                100.0 * r.rel_error,
                r.mean_moment,
                100.0 * r.rel_error_mean,
                r.impulse_common,
                100.0 * r.rel_error_impulse
            ));
        }
        s.push_str(&format!(
            "\nt_common = {:.4} s (the earliest end of any run). Observed order of the mean moment: {}. Richardson extrapolation: {}.\n",
            self.t_common,
            self.observed_order.map_or("none (differences do not shrink)".into(), |p| format!("{p:.2}")),
            self.richardson_mean_moment.map_or("none".into(), |m| format!("{m:.4} N m/m")),
        ));
        s
    }
}
