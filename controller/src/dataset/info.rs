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
    /// `[min, max]` over usable samples of `moment_z`, `mean_moment_z` and `angular_impulse_z`
    /// (2D), or of the mean moment's components and norm (3D: `mean_moment_x`, ..,
    /// `mean_moment_norm`).
    pub moment_ranges: BTreeMap<String, [Real; 2]>,
    /// Usable samples per rotation tendency (3D: the mean moment's largest component's axis
    /// and sign, `+x`, `-z`, ..).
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
        if let Some(r) = &s.result_3d {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                widen(
                    &mut i.moment_ranges,
                    &format!("mean_moment_{axis}"),
                    r.mean_moment[k],
                );
            }
            widen(
                &mut i.moment_ranges,
                "mean_moment_norm",
                norm(r.mean_moment),
            );
            *i.tendencies
                .entry(dominant_axis(r.mean_moment))
                .or_default() += 1;
        }
    }
    if let Some(p) = plot {
        draw(p, &m, &samples).map_err(|e| DatasetError::invalid("plot", e.to_string()))?;
    }
    Ok(i)
}

fn norm(v: [Real; 3]) -> Real {
    v.iter().map(|c| c * c).sum::<Real>().sqrt()
}

/// A 3D moment's tendency as its largest component's axis and sign: `+x`, `-z`, ...
fn dominant_axis(m: [Real; 3]) -> String {
    let k = (0..3).fold(0, |a, k| if m[k].abs() > m[a].abs() { k } else { a });
    format!(
        "{}{}",
        if m[k] < 0.0 { '-' } else { '+' },
        ["x", "y", "z"][k]
    )
}

/// What the plot draws of a sample: a 2D sample's mean moment, a 3D sample's mean moment's
/// norm.
fn plotted_moment(s: &Sample) -> Option<Real> {
    match (&s.result, &s.result_3d) {
        (Some(r), _) => Some(r.mean_moment_z),
        (None, Some(r)) => Some(norm(r.mean_moment)),
        (None, None) => None,
    }
}

fn draw(path: &Path, m: &Manifest, samples: &[Sample]) -> Result<(), Box<dyn std::error::Error>> {
    sim::output::register_font();
    let volumetric = m.ranges_3d.is_some();
    let keys: [&str; 4] = match (m.map, volumetric) {
        (super::MapKind::Preshape, false) => ["t1_deg", "t3_deg", "palm_x", "approach_deg"],
        (super::MapKind::Approach, false) => ["aperture", "palm_x", "palm_y", "approach_deg"],
        (super::MapKind::Preshape, true) => [
            "index_proximal_deg",
            "thumb_proximal_deg",
            "palm_dx",
            "palm_roll_deg",
        ],
        (super::MapKind::Approach, true) => ["aperture", "palm_dx", "palm_dz", "palm_roll_deg"],
    };
    let (what, unit) = if volumetric {
        ("|mean moment|", "N m")
    } else {
        ("mean moment", "N m / m")
    };
    let root = BitMapBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 2));
    let usable: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.usable && plotted_moment(s).is_some())
        .collect();
    for (panel, key) in panels.iter().zip(keys) {
        let pts: Vec<(Real, Real)> = usable
            .iter()
            .filter_map(|s| Some((*s.features.get(key)?, plotted_moment(s)?)))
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
            .caption(format!("{what} vs {key}"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart.configure_mesh().x_desc(key).y_desc(unit).draw()?;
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
    let volumetric = samples.iter().any(|s| s.scene_3d.is_some());
    out.push_str(if volumetric {
        ",end_reason,sim_time_s,mean_moment_x,mean_moment_y,mean_moment_z,mean_force_x,mean_force_y,mean_force_z\n"
    } else {
        ",end_reason,contact_time_s,moment_z,mean_moment_z,angular_impulse_z,force_x,force_y,rotation\n"
    });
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
        if volumetric {
            match &s.result_3d {
                Some(r) => out.push_str(&format!(
                    ",{:?},{},{},{},{},{},{},{}\n",
                    r.end_reason,
                    r.sim_time_s,
                    r.mean_moment[0],
                    r.mean_moment[1],
                    r.mean_moment[2],
                    r.mean_force[0],
                    r.mean_force[1],
                    r.mean_force[2]
                )),
                None => out.push_str(",,,,,,,,\n"),
            }
            continue;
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
