//! `preshape bench effects`: what each optional effect costs. The example scene at one preset
//! is run for a fixed simulated time, first plain, then with one effect switched on at a time;
//! for each run the table gives the steps, the wall time, the time per step and the time the
//! effect's own stage took. A free surface also changes the step (the sound speed must exceed
//! the fall speed of the water), which is why its steps are reported separately from its stage
//! time. `--dimension 3` measures the 3D grid's one optional effect, a free object, against the
//! held one ([`run_3d`]). Nothing is asserted; the numbers belong to this machine.

use anyhow::Result;
use sim::scene::spec::ComplianceSpec;
use sim::scene::spec3d::Motion3d;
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
    /// 3: the 3D grid's optional effect instead, a free object's rigid-body coupling (the pinch
    /// example over the cube at 1 cm, held and free in alternation).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    dimension: u8,
    /// With `--dimension 3`: how many held-free pairs to run.
    #[arg(long, default_value_t = 3)]
    pairs: usize,
}

/// The 3D pinch example over the cube (contract section 2a) held, then free, `pairs` times in
/// alternation, so that the machine's drift falls on both: each run's steps and wall time per
/// step, and the free object's cost as the ratio of the two medians. The free object's extra
/// work is its surface band found anew every step and its rigid motion in the forcing.
fn run_3d(a: &Args) -> Result<()> {
    let base = scene::parse_spec3d(include_str!("../../../examples/scenes/cube_pinch_3d.json"))?;
    let mut rows = Vec::new();
    let (mut held, mut free) = (Vec::new(), Vec::new());
    for pair in 0..a.pairs.max(1) {
        for motion in [Motion3d::Fixed, Motion3d::Free] {
            let mut spec = base.clone();
            if let Some(o) = spec.object.as_mut() {
                o.motion = motion;
            }
            let r = sim::simulate_3d(&sim::scene::Scene3d::check(&spec)?)?;
            let ms = 1e3 * r.wall_time_s / r.steps.max(1) as f64;
            match motion {
                Motion3d::Fixed => held.push(ms),
                Motion3d::Free => free.push(ms),
            }
            rows.push(serde_json::json!({
                "pair": pair,
                "object": if motion == Motion3d::Free { "free" } else { "held" },
                "steps": r.steps,
                "wall_time_s": r.wall_time_s,
                "ms_per_step": ms,
            }));
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (h, f) = (median(&mut held), median(&mut free));
    let threads = rayon::current_num_threads();
    if a.json {
        let out = serde_json::json!({ "threads": threads, "runs": rows, "free_over_held": f / h });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!("threads: {threads}; the 3D pinch example over the cube at 1 cm, to contact\n");
    println!("| pair | object | steps | wall (s) | ms/step |");
    println!("|---|---|---|---|---|");
    for r in &rows {
        println!(
            "| {} | {} | {} | {:.2} | {:.1} |",
            r["pair"],
            r["object"].as_str().unwrap_or(""),
            r["steps"],
            r["wall_time_s"].as_f64().unwrap_or(0.0),
            r["ms_per_step"].as_f64().unwrap_or(0.0),
        );
    }
    println!(
        "\nmedian ms/step: held {h:.1}, free {f:.1}; free / held {:.2}",
        f / h
    );
    Ok(())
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
    if a.dimension == 3 {
        return run_3d(&a);
    }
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
