//! The training curve as data (`curve.csv`) and as a picture (`curve.png`).

use super::config::EpochRecord;
use crate::model::error::ModelError;
use plotters::prelude::*;
use std::path::Path;

pub fn write_curve(dir: &Path, curve: &[EpochRecord], best_epoch: usize) -> Result<(), ModelError> {
    let mut csv = String::from("epoch,train_loss,validation_loss,learning_rate,wall_time_s\n");
    for r in curve {
        csv.push_str(&format!(
            "{},{},{},{},{}\n",
            r.epoch, r.train_loss, r.validation_loss, r.learning_rate, r.wall_time_s
        ));
    }
    let path = dir.join("curve.csv");
    std::fs::write(&path, csv).map_err(|e| ModelError::io(&path, e))?;
    let png = dir.join("curve.png");
    draw(&png, curve, best_epoch).map_err(|e| ModelError::invalid("curve.png", e.to_string()))
}

fn draw(path: &Path, curve: &[EpochRecord], best: usize) -> Result<(), Box<dyn std::error::Error>> {
    sim::output::register_font();
    let root = BitMapBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let losses = curve
        .iter()
        .flat_map(|r| [r.train_loss, r.validation_loss])
        .filter(|v| *v > 0.0 && v.is_finite());
    let (lo, hi) = losses.fold((f64::MAX, f64::MIN), |a, v| (a.0.min(v), a.1.max(v)));
    if curve.is_empty() || hi <= lo {
        root.present()?;
        return Ok(());
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("training curve (best epoch {best})"),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            1usize..curve.len().max(2),
            (lo * 0.8..hi * 1.25).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("epoch")
        .y_desc("MSE (standardised)")
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            curve.iter().map(|r| (r.epoch, r.train_loss)),
            BLUE.stroke_width(2),
        ))?
        .label("training")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(LineSeries::new(
            curve.iter().map(|r| (r.epoch, r.validation_loss)),
            RED.stroke_width(2),
        ))?
        .label("validation")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    Ok(())
}
