//! `preshape dataset info` and `preshape dataset export --csv`.

use super::error::DatasetError;
use super::manifest::{read_dataset, Counts, Manifest};
use super::sample::Sample;
use plotters::prelude::*;
use serde::Serialize;
use sim::units::Real;
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Clone, Serialize)]
pub struct Info {
    pub map: String,
    pub samples: usize,
    pub counts: Counts,
    /// `[min, max]` of every feature over the usable samples.
    pub feature_ranges: BTreeMap<String, [Real; 2]>,
    /// `[min, max]` of `moment_z`, `mean_moment_z` and `angular_impulse_z` over usable samples.
    pub moment_ranges: BTreeMap<String, [Real; 2]>,
    /// Usable samples per rotation tendency.
    pub tendencies: BTreeMap<String, usize>,
}

fn widen(map: &mut BTreeMap<String, [Real; 2]>, key: &str, v: Real) {
    let e = map
        .entry(key.to_string())
        .or_insert([Real::INFINITY, Real::NEG_INFINITY]);
    e[0] = e[0].min(v);
    e[1] = e[1].max(v);
}

/// Summarises a dataset and, when `plot` is given, draws its mean moments against the main
/// parameters there.
pub fn info(dir: &Path, plot: Option<&Path>) -> Result<Info, DatasetError> {
    let (m, samples) = read_dataset(dir)?;
    let mut i = Info {
        map: m.map.name().into(),
        samples: samples.len(),
        counts: m.counts.clone(),
        feature_ranges: BTreeMap::new(),
        moment_ranges: BTreeMap::new(),
        tendencies: BTreeMap::new(),
    };
    for s in samples.iter().filter(|s| s.usable) {
        for (k, v) in &s.features {
            widen(&mut i.feature_ranges, k, *v);
        }
        if let Some(r) = &s.result {
            widen(&mut i.moment_ranges, "moment_z", r.moment_z);
            widen(&mut i.moment_ranges, "mean_moment_z", r.mean_moment_z);
            widen(
                &mut i.moment_ranges,
                "angular_impulse_z",
                r.angular_impulse_z,
            );
            *i.tendencies
                .entry(format!("{:?}", r.tendency.rotation).to_lowercase())
                .or_default() += 1;
        }
    }
    if let Some(p) = plot {
        draw(p, &m, &samples).map_err(|e| DatasetError::invalid("plot", e.to_string()))?;
    }
    Ok(i)
}

fn draw(path: &Path, m: &Manifest, samples: &[Sample]) -> Result<(), Box<dyn std::error::Error>> {
    sim::output::register_font();
    let keys: [&str; 4] = match m.map {
        super::MapKind::Preshape => ["t1_deg", "t3_deg", "palm_x", "approach_deg"],
        super::MapKind::Approach => ["aperture", "palm_x", "palm_y", "approach_deg"],
    };
    let root = BitMapBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 2));
    let usable: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.usable && s.result.is_some())
        .collect();
    for (panel, key) in panels.iter().zip(keys) {
        let pts: Vec<(Real, Real)> = usable
            .iter()
            .filter_map(|s| Some((*s.features.get(key)?, s.result.as_ref()?.mean_moment_z)))
            .collect();
        let (x0, x1) = pts
            .iter()
            .fold((Real::MAX, Real::MIN), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        let (y0, y1) = pts
            .iter()
            .fold((Real::MAX, Real::MIN), |a, p| (a.0.min(p.1), a.1.max(p.1)));
        if pts.is_empty() || x1 <= x0 || y1 <= y0 {
            continue;
        }
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("mean moment vs {key}"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(key)
            .y_desc("N m / m")
            .draw()?;
        chart.draw_series(
            pts.iter()
                .map(|p| Circle::new(*p, 2, BLUE.mix(0.6).filled())),
        )?;
    }
    root.present()?;
    Ok(())
}

/// The dataset as CSV: one row per sample, its features and its result summary.
pub fn export_csv(dir: &Path) -> Result<String, DatasetError> {
    let (_, samples) = read_dataset(dir)?;
    let mut keys: Vec<String> = samples
        .iter()
        .flat_map(|s| s.features.keys().cloned())
        .collect();
    keys.sort();
    keys.dedup();
    let mut out = String::from("index,usable,reason");
    for k in &keys {
        out.push(',');
        out.push_str(k);
    }
    out.push_str(",end_reason,contact_time_s,moment_z,mean_moment_z,angular_impulse_z,force_x,force_y,rotation\n");
    for s in &samples {
        let reason = s
            .reason
            .clone()
            .unwrap_or_default()
            .replace(['"', '\n'], "'");
        out.push_str(&format!("{},{},\"{}\"", s.index, s.usable, reason));
        for k in &keys {
            out.push(',');
            if let Some(v) = s.features.get(k) {
                out.push_str(&v.to_string());
            }
        }
        match &s.result {
            Some(r) => out.push_str(&format!(
                ",{:?},{},{},{},{},{},{},{:?}\n",
                r.end_reason,
                r.contact_time_s.map_or(String::new(), |t| t.to_string()),
                r.moment_z,
                r.mean_moment_z,
                r.angular_impulse_z,
                r.force[0],
                r.force[1],
                r.tendency.rotation
            )),
            None => out.push_str(",,,,,,,,\n"),
        }
    }
    Ok(out)
}
