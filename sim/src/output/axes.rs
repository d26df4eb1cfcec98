//! Readable axes at every scale: tick labels in a notation that fits the axis's range, and
//! legends placed in the corner of the plot that the data leaves emptiest.

use crate::units::Real;
use plotters::chart::SeriesLabelPosition;

/// The label of tick `v` on an axis spanning `lo..hi`: fixed-point with just enough decimals to
/// tell ticks a tenth of the span apart when the values are of everyday size (0.01 to 1e5),
/// scientific notation otherwise (the symmetric pinch's moments are about 1e-10); a tick within
/// a millionth of the span of zero reads `0`, never `-0.0`.
pub fn tick_label(v: Real, lo: Real, hi: Real) -> String {
    let span = (hi - lo).abs();
    if !v.is_finite() || !span.is_finite() || span == 0.0 {
        return format!("{v}");
    }
    if v.abs() <= 1e-6 * span {
        return "0".into();
    }
    let step = span / 10.0;
    let scale = lo.abs().max(hi.abs());
    if (1e-2..1e5).contains(&scale) {
        let decimals = (-step.log10().floor()).clamp(0.0, 12.0) as usize;
        format!("{v:.decimals$}")
    } else {
        // Mantissa digits enough to separate ticks `step` apart at this scale.
        let digits = (scale / step).log10().ceil().clamp(0.0, 12.0) as usize;
        format!("{v:.digits$e}")
    }
}

/// A value for a legend or note: four decimals at everyday sizes, four significant digits in
/// scientific notation for tiny or huge ones, `0` for zero.
pub fn value_label(v: Real) -> String {
    if v == 0.0 || !v.is_finite() {
        format!("{v}")
    } else if (1e-2..1e5).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

/// The corner of a plot over `x` and `y` whose quarter-sized box (40% of the width, 30% of
/// the height) holds the fewest of `points`: where a legend hides the least.
pub fn quiet_corner(
    points: impl Iterator<Item = (Real, Real)>,
    x: (Real, Real),
    y: (Real, Real),
) -> SeriesLabelPosition {
    let (w, h) = ((x.1 - x.0).max(1e-300), (y.1 - y.0).max(1e-300));
    // upper left, upper right, lower left, lower right
    let mut counts = [0usize; 4];
    for (px, py) in points {
        let (u, v) = ((px - x.0) / w, (py - y.0) / h);
        let (left, right) = (u <= 0.4, u >= 0.6);
        let (low, high) = (v <= 0.3, v >= 0.7);
        counts[0] += usize::from(left && high);
        counts[1] += usize::from(right && high);
        counts[2] += usize::from(left && low);
        counts[3] += usize::from(right && low);
    }
    let corners = [
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::LowerLeft,
        SeriesLabelPosition::LowerRight,
    ];
    // The first of the emptiest, in the order above (upper right before lower ones on ties
    // would hide titles less often, but upper left reads first).
    let best = (0..4).min_by_key(|k| counts[*k]).unwrap_or(1);
    corners[best].clone()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_ranges_get_scientific_labels_that_differ() {
        let (lo, hi) = (-3e-10, 2e-10);
        let labels: Vec<String> = (0..=5)
            .map(|k| tick_label(lo + (hi - lo) * k as Real / 5.0, lo, hi))
            .collect();
        for l in &labels {
            assert!(l.contains('e') || l == "0", "{l}");
        }
        let mut unique = labels.clone();
        unique.dedup();
        assert_eq!(unique.len(), labels.len(), "{labels:?}");
    }

    #[test]
    fn everyday_ranges_get_fixed_decimals_and_zero_is_zero() {
        assert_eq!(tick_label(0.15, -0.2, 0.3), "0.15");
        assert_eq!(tick_label(-1e-18, -0.2, 0.3), "0");
        assert_eq!(tick_label(250.0, 0.0, 1000.0), "250");
    }

    #[test]
    fn the_legend_goes_where_the_curve_is_not() {
        // A curve along the top edge: the legend belongs at the bottom.
        let pts = (0..100).map(|k| (k as Real / 99.0, 0.95));
        let c = quiet_corner(pts, (0.0, 1.0), (0.0, 1.0));
        assert!(matches!(c, SeriesLabelPosition::LowerLeft), "{c:?}");
    }
}
