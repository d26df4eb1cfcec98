//! `preshape bench effects`: what each optional effect costs. The example scene at one preset
//! is run for a fixed simulated time, first plain, then with one effect switched on at a time;
//! for each run the table gives the steps, the wall time, the time per step and the time the
//! effect's own stage took. A free surface also changes the step (the sound speed must exceed
//! the fall speed of the water), which is why its steps are reported separately from its stage
//! time. Nothing is asserted; the numbers belong to this machine.

use anyhow::Result;
use sim::scene::spec::ComplianceSpec;
use sim::scene::{self, Motion, Preset, SceneSpec};

#[derive(clap::Args)]
pub struct Args {
    /// Resolution preset of every run.
    #[arg(long, default_value = "fast", value_parser = super::simulate::parse_preset)]
    preset: Preset,
    /// Simulated time of every run (s); short enough that no run reaches contact.
    #[arg(long, default_value_t = 0.3)]
    duration_s: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// `(name of the effect, how the example is changed to ask for it)`.
type Variant = (&'static str, fn(&mut SceneSpec));

fn spring() -> Option<ComplianceSpec> {
    Some(ComplianceSpec {
        stiffness: 2000.0,
        damping: 2.0,
    })
}

const VARIANTS: [Variant; 6] = [
    ("none (immersed, fixed object)", |_| {}),
    ("gravity + free_surface (fill_height 0.95)", |s| {
        s.fluid.fill_height = Some(0.95)
    }),
    ("laminar_viscosity (1e-4 m^2/s)", |s| {
        s.fluid.viscosity = 1e-4
    }),
    ("rigid_body (free object)", |s| {
        if let Some(o) = s.object.as_mut() {
            o.motion = Motion::Free;
        }
    }),
    ("object_springs", |s| {
        if let Some(o) = s.object.as_mut() {
            o.compliance = spring();
        }
    }),
    ("finger_springs", |s| {
        if let Some(h) = s.hand.as_mut() {
            h.compliance = spring();
        }
    }),
];

pub fn run(a: Args) -> Result<()> {
    let mut base = scene::parse_spec(scene::EXAMPLE_SCENE_JSON)?;
    // SPH's effects: the example names no method and would run the grid where it can.
    base.numerics.method = sim::scene::Method::Sph;
    let mut rows = Vec::new();
    for (name, change) in VARIANTS {
        let mut spec = base.clone();
        spec.preset = Some(a.preset);
        spec.duration_s = a.duration_s;
        change(&mut spec);
        let r = sim::run_spec(&spec, None)?;
        let effect_s: f64 = r
            .timings
            .iter()
            .filter(|(k, _)| sim::effects::NAMES.contains(&k.as_str()))
            .fold(0.0, |sum, (_, v)| sum + v);
        rows.push(serde_json::json!({
            "effect": name,
            "steps": r.steps,
            "wall_time_s": r.wall_time_s,
            "ms_per_step": 1e3 * r.wall_time_s / r.steps.max(1) as f64,
            "effect_stage_s": effect_s,
            "effect_share": effect_s / r.wall_time_s.max(1e-12),
            "sound_speed": r.diagnostics.sound_speed,
            "timings": r.timings,
        }));
    }
    let threads = rayon::current_num_threads();
    if a.json {
        let out = serde_json::json!({ "threads": threads, "preset": a.preset.name(), "duration_s": a.duration_s, "runs": rows });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!(
        "threads: {threads}; example scene at the {} preset for {} s simulated\n",
        a.preset.name(),
        a.duration_s
    );
    println!(
        "| effect | steps | c0 (m/s) | wall (s) | ms/step | effect stage (s) | share of wall |"
    );
    println!("|---|---|---|---|---|---|---|");
    for r in rows {
        println!(
            "| {} | {} | {:.1} | {:.2} | {:.3} | {:.3} | {:.1}% |",
            r["effect"].as_str().unwrap_or(""),
            r["steps"],
            r["sound_speed"].as_f64().unwrap_or(0.0),
            r["wall_time_s"].as_f64().unwrap_or(0.0),
            r["ms_per_step"].as_f64().unwrap_or(0.0),
            r["effect_stage_s"].as_f64().unwrap_or(0.0),
            100.0 * r["effect_share"].as_f64().unwrap_or(0.0),
        );
    }
    Ok(())
}
