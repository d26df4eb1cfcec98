//! What the product measures: the force and moment of the fluid on the object, per surface cell
//! and in total about its centre of gravity, and their history over the run.
//!
//! The loads follow the thesis's definition (eqs. 4.7-4.8): each surface cell carries
//! `F_i = -p_i A_i n_i` and `M = sum_i r_i x F_i`. Each method fills them its own way: SPH from
//! the pressure sampled along the outline, with the pair reactions as a cross-check
//! (`sph::loads`); the grid from its immersed-boundary forcing and surface integral
//! (`grid::loads`). Here: the loads of one instant, their history over the run and the
//! averages taken of it.

use crate::units::{cross, Real, Vec2, Vec3};

/// The loads on the object at one instant.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Loads {
    /// Net force per surface cell (N/m).
    pub cell_forces: Vec<Vec2>,
    /// Moment of each cell's particle forces about the centre of gravity (N*m/m).
    pub cell_moments: Vec<Real>,
    pub force: Vec2,
    pub moment: Real,
}

impl Loads {
    pub fn empty(cells: usize) -> Loads {
        Loads {
            cell_forces: vec![Vec2::ZERO; cells],
            cell_moments: vec![0.0; cells],
            ..Loads::default()
        }
    }

    pub fn add(&mut self, cell: usize, arm: Vec2, f: Vec2) {
        self.cell_forces[cell] += f;
        self.cell_moments[cell] += cross(arm, f);
    }

    pub fn close(mut self) -> Loads {
        self.force = self.cell_forces.iter().fold(Vec2::ZERO, |a, b| a + *b);
        self.moment = self.cell_moments.iter().sum();
        self
    }
}

/// The loads on a 3D object at one instant: the force (N) and the moment vector about its
/// centre of gravity (N m) of each surface cell, and their sums.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Loads3d {
    pub cell_forces: Vec<Vec3>,
    pub cell_moments: Vec<Vec3>,
    pub force: Vec3,
    pub moment: Vec3,
}

impl Loads3d {
    pub fn empty(cells: usize) -> Loads3d {
        Loads3d {
            cell_forces: vec![Vec3::ZERO; cells],
            cell_moments: vec![Vec3::ZERO; cells],
            ..Loads3d::default()
        }
    }

    pub fn add(&mut self, cell: usize, arm: Vec3, f: Vec3) {
        self.cell_forces[cell] += f;
        self.cell_moments[cell] += arm.cross(f);
    }

    pub fn close(mut self) -> Loads3d {
        self.force = self.cell_forces.iter().sum();
        self.moment = self.cell_moments.iter().sum();
        self
    }
}

/// What a history's sample at `t_k` stands for, which decides how it is integrated in time.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Sampling {
    /// The load at the instant `t_k` (SPH's pressure at the particles): trapezoid rule.
    #[default]
    Instants,
    /// The load averaged over the step `(t_{k-1}, t_k]` (the grid's pressure is the step's
    /// impulse over `dt`): each value held over its own step. The trapezoid rule spreads half
    /// of each step's impulse over the next step, which is counted at the next step's length:
    /// an impulsive first step followed by shorter ones is counted short, and the mean moment
    /// depends on the step.
    StepAverages,
}

/// The loads at every step, for the time series and the end-of-run window averages.
#[derive(Debug, Clone, Default)]
pub struct History {
    pub sampling: Sampling,
    pub t: Vec<Real>,
    pub loads: Vec<Loads>,
    /// Moment from the particle pair reactions, the cross-check of `loads[k].moment`.
    pub reaction_moment: Vec<Real>,
    /// The grid's moment of the pressure alone at every step (empty for SPH), from
    /// `grid::loads::pressure_volume_moment`.
    pub pressure_moment: Vec<Real>,
}

impl History {
    pub fn push(&mut self, t: Real, loads: Loads, reaction_moment: Real) {
        self.t.push(t);
        self.loads.push(loads);
        self.reaction_moment.push(reaction_moment);
    }

    /// Time average of `value` over the last `window` seconds (trapezoid rule, the window's
    /// start interpolated); the whole run if it is shorter. Returns `(average, window used)`.
    pub fn window_average(&self, window: Real, value: impl Fn(&Loads) -> Real) -> (Real, Real) {
        let v: Vec<Real> = self.loads.iter().map(value).collect();
        window_average_of(&self.t, &v, window, self.sampling)
    }

    /// Time-weighted standard deviation of the moment over the last `window` seconds.
    pub fn moment_window_std(&self, window: Real) -> Real {
        let (mean, _) = self.window_average(window, |l| l.moment);
        let (sq, _) = self.window_average(window, |l| (l.moment - mean).powi(2));
        sq.max(0.0).sqrt()
    }

    /// `int_0^T value dt`, by the rule of the history's sampling.
    pub fn integral(&self, value: impl Fn(&Loads) -> Real) -> Real {
        let v: Vec<Real> = self.loads.iter().map(value).collect();
        match self.sampling {
            Sampling::Instants => trapezoid(&self.t, &v),
            Sampling::StepAverages => {
                held_integral(&self.t, &v, Real::NEG_INFINITY, Real::INFINITY)
            }
        }
    }

    /// `int_0^T M dt` (N*m*s/m).
    pub fn angular_impulse(&self) -> Real {
        self.integral(|l| l.moment)
    }

    /// The run's mean of the pressure's moment, held over each step as the grid's loads are;
    /// `None` without one value per step.
    pub fn pressure_mean_moment(&self) -> Option<Real> {
        let end = *self.t.last()?;
        (self.pressure_moment.len() == self.t.len() && end > 0.0).then(|| {
            held_integral(
                &self.t,
                &self.pressure_moment,
                Real::NEG_INFINITY,
                Real::INFINITY,
            ) / end
        })
    }
}

/// `int v dt` by the trapezoid rule.
pub fn trapezoid(t: &[Real], v: &[Real]) -> Real {
    t.windows(2)
        .zip(v.windows(2))
        .map(|(t, v)| 0.5 * (v[0] + v[1]) * (t[1] - t[0]))
        .sum()
}

/// `int_a^b v dt` with `v[k]` held over `(t[k-1], t[k]]` (step averages).
fn held_integral(t: &[Real], v: &[Real], a: Real, b: Real) -> Real {
    (1..t.len())
        .map(|k| {
            let (lo, hi) = (t[k - 1].max(a), t[k].min(b));
            if hi > lo {
                v[k] * (hi - lo)
            } else {
                0.0
            }
        })
        .sum()
}

/// Time average of samples `v` at times `t` over `[a, b]` by the rule of `sampling`.
pub fn interval_average_of(t: &[Real], v: &[Real], a: Real, b: Real, sampling: Sampling) -> Real {
    match sampling {
        Sampling::Instants => interval_average(t, v, a, b),
        Sampling::StepAverages => held_integral(t, v, a, b) / (b - a),
    }
}

/// [`window_average`] by the rule of `sampling`.
pub fn window_average_of(t: &[Real], v: &[Real], window: Real, sampling: Sampling) -> (Real, Real) {
    match sampling {
        Sampling::Instants => window_average(t, v, window),
        Sampling::StepAverages => {
            let n = t.len();
            if n < 2 {
                return (v.last().copied().unwrap_or(0.0), 0.0);
            }
            let t_end = t[n - 1];
            let t0 = (t_end - window).max(t[0]);
            if t_end - t0 <= 0.0 {
                return (v[n - 1], 0.0);
            }
            (held_integral(t, v, t0, t_end) / (t_end - t0), t_end - t0)
        }
    }
}

/// Time average of samples `v` at times `t` over `[a, b]` (trapezoid rule, ends interpolated).
pub fn interval_average(t: &[Real], v: &[Real], a: Real, b: Real) -> Real {
    let mut integral = 0.0;
    for k in 1..t.len() {
        let (t0, t1) = (t[k - 1], t[k]);
        if t1 <= a || t0 >= b || t1 <= t0 {
            continue;
        }
        let at = |x: Real| v[k - 1] + (v[k] - v[k - 1]) * (x - t0) / (t1 - t0);
        let (lo, hi) = (t0.max(a), t1.min(b));
        integral += 0.5 * (at(lo) + at(hi)) * (hi - lo);
    }
    integral / (b - a)
}

/// Time average of samples `v` at times `t` over `[t_end - window, t_end]`.
pub fn window_average(t: &[Real], v: &[Real], window: Real) -> (Real, Real) {
    let n = t.len();
    if n == 0 {
        return (0.0, 0.0);
    }
    let t_end = t[n - 1];
    let t0 = (t_end - window).max(t[0]);
    if n == 1 || t_end - t0 <= 0.0 {
        return (v[n - 1], 0.0);
    }
    let mut integral = 0.0;
    for k in 1..n {
        let (a, b) = (t[k - 1], t[k]);
        if b <= t0 {
            continue;
        }
        let (mut ta, mut va) = (a, v[k - 1]);
        if a < t0 {
            let s = (t0 - a) / (b - a);
            va += s * (v[k] - v[k - 1]);
            ta = t0;
        }
        integral += 0.5 * (va + v[k]) * (b - ta);
    }
    (integral / (t_end - t0), t_end - t0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_average_of_a_ramp_is_its_midpoint() {
        let t: Vec<Real> = (0..=100).map(|k| k as Real * 0.01).collect();
        let v: Vec<Real> = t.iter().map(|t| 3.0 * t).collect();
        let (avg, w) = window_average(&t, &v, 0.155);
        assert!((w - 0.155).abs() < 1e-12);
        assert!((avg - 3.0 * (1.0 - 0.155 / 2.0)).abs() < 1e-12, "{avg}");
        assert!((trapezoid(&t, &v) - 1.5).abs() < 1e-12);
        assert!((interval_average(&t, &v, 0.205, 0.5) - 3.0 * 0.3525).abs() < 1e-12);
    }

    /// Step averages are held over their own step: an impulse `I` delivered in a first step of
    /// `dt` (the value `I / dt`) followed by steps of `dt / 4` integrates to `I`, where the
    /// trapezoid rule spreads half of it over the next, shorter step and counts `5 I / 8`.
    #[test]
    fn step_averages_keep_an_impulsive_first_step_whole() {
        for dt in [0.01_f64, 0.001] {
            let mut t = vec![0.0, dt];
            while *t.last().expect("times") < 0.1 - 1e-12 {
                t.push(t.last().expect("times") + 0.25 * dt);
            }
            let end = *t.last().expect("times");
            let mut v = vec![0.0; t.len()];
            v[1] = 2.0 / dt;
            let held = interval_average_of(&t, &v, 0.0, end, Sampling::StepAverages) * end;
            assert!((held - 2.0).abs() < 1e-9, "{held}");
            let trapezoid = interval_average(&t, &v, 0.0, end) * end;
            assert!((trapezoid - 1.25).abs() < 1e-9, "{trapezoid}");
            // The last 0.05 s hold the constant tail only.
            v.iter_mut().skip(2).for_each(|x| *x = 3.0);
            let (w, used) = window_average_of(&t, &v, 0.05, Sampling::StepAverages);
            assert!(
                (w - 3.0).abs() < 1e-12 && (used - 0.05).abs() < 1e-12,
                "{w} {used}"
            );
        }
    }
}
