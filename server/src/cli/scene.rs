//! `preshape scene --scene FILE [--out DIR] [--frames N]`: a scene checked without running it,
//! for whoever writes scenes. It prints what the scene is (JSON: the resolution, the hand, the
//! gap between hand and object at the start and when the prescribed motion reaches contact), or
//! the error naming the field at fault; with `--out` a 3D scene's bodies are written as
//! ParaView surfaces at `N` instants from the start to contact (`DIR/bodies_NNNN.vtk`).

use anyhow::{Context, Result};
use serde_json::json;
use sim::scene;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Scene JSON file, 2D or 3D; the example scene when omitted.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Directory for a 3D scene's bodies as VTK surfaces.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Instants written into DIR, from the start to contact (or `duration_s`).
    #[arg(long, default_value_t = 5)]
    frames: usize,
}

pub fn run(a: Args) -> Result<()> {
    let json = super::simulate::read_scene(&a.scene)?;
    let summary = if scene::dimension_of(&json) == Some(3) {
        let s = scene::Scene3d::check(&scene::parse_spec3d(&json)?)?;
        let summary = s.summary();
        if let Some(dir) = &a.out {
            let end = summary.predicted_contact_s.unwrap_or(s.duration);
            write_bodies(&s, end, a.frames, dir)?;
        }
        let hand = s.hand.as_ref().map(|h| {
            json!({
                "fingers": summary.fingers,
                "tips_start": h.tips_at(0.0).iter().map(|p| p.to_array()).collect::<Vec<_>>(),
            })
        });
        json!({
            "dimension": 3,
            "spacing": summary.spacing,
            "cells": summary.cells,
            "hand": hand,
            "gap_start_m": summary.gap_start_m,
            "predicted_contact_s": summary.predicted_contact_s,
            "simulated": false,
            "note": format!("{}; `preshape simulate --scene` runs it on the grid", summary.describe()),
        })
    } else {
        if a.out.is_some() {
            anyhow::bail!("--out: only a 3D scene's bodies are written; `preshape simulate --out` draws a 2D one");
        }
        let spec = scene::parse_spec(&json)?;
        let s = sim::Scene::check(&spec)?;
        let outline = s.hand.as_ref().map(|h| h.outline(s.spacing));
        let contact = outline
            .as_ref()
            .and_then(|o| sim::contact::first_touch(&s, o, s.duration));
        json!({
            "dimension": 2,
            "method": s.numerics.method.name(),
            "method_reason": s.method_reason,
            "spacing": s.spacing,
            "cfl": s.numerics.cfl(),
            "gap_start_m": sim::contact::gap_at(&s, 0.0),
            "predicted_contact_s": contact,
            "simulated": false,
        })
    };
    println!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}

/// The bodies at `frames` instants evenly from 0 to `end` (s).
fn write_bodies(s: &scene::Scene3d, end: f64, frames: usize, dir: &PathBuf) -> Result<()> {
    if frames == 0 {
        anyhow::bail!("--frames: at least 1 with --out");
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("--out: cannot create {}", dir.display()))?;
    for k in 0..frames {
        let t = if frames == 1 {
            0.0
        } else {
            end * k as f64 / (frames - 1) as f64
        };
        let path = dir.join(format!("bodies_{k:04}.vtk"));
        let mut f = std::io::BufWriter::new(
            std::fs::File::create(&path)
                .with_context(|| format!("--out: cannot write {}", path.display()))?,
        );
        sim::output::geometry3d::write_vtk(&mut f, s, t)?;
    }
    Ok(())
}
