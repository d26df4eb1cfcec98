//! Scenes run with the grid method (`numerics.method: "grid"`): the same contract as SPH
//! (symmetry, mirror, every result field), serial and parallel identical, what it cannot carry
//! refused naming `numerics.method`, and hard cases that end finite and stable or are refused.

mod common;

use common::example;
use sim::result::{EndReason, Rotation};
use sim::scene::{Method, SceneSpec};
use sim::{SimError, SimResult};

/// The example scene with the grid method at its `fast` preset (1 cm cells), modified by `f`.
fn grid(f: impl FnOnce(&mut SceneSpec)) -> sim::Scene {
    example(|s| {
        s.numerics.method = Method::Grid;
        f(s);
    })
}

fn run(scene: sim::Scene) -> SimResult {
    sim::start(scene)
        .expect("builds")
        .run(|_| {})
        .expect("runs")
}

fn mirror_cell(c: usize) -> usize {
    match c {
        0..=11 => 11 - c,
        _ => 27 - c,
    }
}

/// `fast`'s 1 cm cells, but 99 of them across the 1 m tank: the grid centres a cell on the
/// object (at x = 0.5), and with an odd number of cells that cell is the tank's middle one, so
/// the grid and its walls are mirror images of themselves about x = 0.5. (With 100 cells the
/// grid moves by half a cell and the walls with it: measured 4.6e-5 of the gross cell moments
/// on the symmetric pinch, 0.15% between the tilted pinch and its mirror image.)
fn mirror_symmetric_grid(s: &mut SceneSpec) {
    s.preset = None;
    s.fluid.spacing = 1.0 / 99.0;
    s.numerics.cfl = Some(0.5);
}

/// The symmetric pinch over the square gives no moment: the grid and the scene are mirror
/// images of themselves about x = 0.5, so only the pressure solver's tolerance (1e-6) and
/// rounding separate the halves. Measured: |M| / gross ~ 2e-7 (1e-9 with the solver at 1e-8).
#[test]
fn symmetric_pinch_gives_no_moment_on_the_grid() {
    let r = run(grid(mirror_symmetric_grid));
    assert_eq!(r.resolution.method, "grid");
    assert_eq!(r.end_reason, EndReason::Contact);
    let gross: f64 = r.cell_moments.iter().map(|m| m.abs()).sum();
    println!("symmetric pinch: M = {:.3e}, gross {gross:.4}", r.moment_z);
    assert!(gross > 0.0);
    assert!(
        r.moment_z.abs() <= 1e-6 * gross,
        "{} vs {gross}",
        r.moment_z
    );
    assert_eq!(r.tendency.rotation, Rotation::None);
    for c in 0..16 {
        let (a, b) = (r.cell_moments[c], r.cell_moments[mirror_cell(c)]);
        assert!((a + b).abs() <= 1e-6 * gross, "cells {c}: {a} vs {b}");
    }
}

fn tilted(s: &mut SceneSpec) {
    let h = s.hand.as_mut().expect("hand");
    h.palm.position = [0.53, 0.72];
    h.palm.approach_deg = -95.0;
    h.joint_speeds_rad_s = [-0.4, 0.0, 0.25, 0.0];
}

fn mirrored(s: &mut SceneSpec) {
    let h = s.hand.as_mut().expect("hand");
    h.palm.position[0] = 1.0 - h.palm.position[0];
    h.palm.approach_deg = -180.0 - h.palm.approach_deg;
    let (j, w) = (h.joints_deg, h.joint_speeds_rad_s);
    h.joints_deg = [-j[2], -j[3], -j[0], -j[1]];
    h.joint_speeds_rad_s = [-w[2], -w[3], -w[0], -w[1]];
}

/// Mirroring the scene about the object's axis mirrors the result: moment and horizontal force
/// change sign, the cells trade places, contact comes at the same instant (within 1 us).
#[test]
fn mirrored_scene_gives_the_opposite_moment_on_the_grid() {
    let a = run(grid(|s| {
        tilted(s);
        mirror_symmetric_grid(s);
    }));
    let b = run(grid(|s| {
        tilted(s);
        mirrored(s);
        mirror_symmetric_grid(s);
    }));
    let gross: f64 = a.cell_moments.iter().map(|m| m.abs()).sum();
    println!(
        "tilted: M = {:.6}, mirrored {:.6}, gross {gross:.4}",
        a.moment_z, b.moment_z
    );
    assert!(
        a.moment_z.abs() > 1e-2 * gross,
        "the tilted scene should turn the object"
    );
    assert!((a.moment_z + b.moment_z).abs() <= 1e-6 * gross);
    assert!((a.force[0] + b.force[0]).abs() <= 1e-6 * gross / 0.1);
    for c in 0..16 {
        let (x, y) = (a.cell_moments[c], b.cell_moments[mirror_cell(c)]);
        assert!((x + y).abs() <= 1e-6 * gross, "cell {c}: {x} vs {y}");
    }
    // The step follows the flow's largest speed, which the mirror reproduces up to rounding,
    // so the two runs' steps (and contact instants) agree to about 1e-9 s, not bit for bit.
    let (ta, tb) = (
        a.contact_time_s.expect("contact"),
        b.contact_time_s.expect("contact"),
    );
    assert!((ta - tb).abs() <= 1e-6, "{ta} vs {tb}");
}

/// The immersed-boundary forcing's moment (the record on a fixed object) and the surface
/// integral's (eqs. 4.7-4.8, the cross-check, whose cells are `cell_moments`) are two
/// independent estimates; at the standard grid they agree within 5% on the tilted pinch
/// (measured 2.9% here; 4.2% and 0.6% on the offset tilted example at 5 and 3.5 mm), and the
/// cells sum to the cross-check.
#[test]
fn surface_and_forcing_moments_agree() {
    let r = run(grid(|s| {
        tilted(s);
        s.preset = Some(sim::scene::Preset::Standard);
    }));
    let (m, x) = (r.moment_z, r.diagnostics.reaction_moment_z);
    println!("forcing moment {m:.5}, surface moment {x:.5}");
    assert!((m - x).abs() <= 0.05 * m.abs(), "{m} vs {x}");
    let cells: f64 = r.cell_moments.iter().sum();
    assert!(
        (cells - x).abs() <= 1e-9 * x.abs().max(1e-12),
        "{cells} vs {x}"
    );
}

/// A scene moved by a fraction of a cell is the same scene: its moment should not depend on
/// where the outlines fall between grid points. Until 0.4.2 it did: the band samples an
/// axis-aligned face at one sub-cell offset along its whole length, so the square of the
/// unequal-speed pinch acted as if moved by up to +-0.4 of a cell, and moving the whole scene by
/// 1/4, 1/2 and 3/4 of a cell along the diagonal gave -0.0692, -0.0748, -0.0715 and -0.0530
/// N m/m at 5 mm (+-16%). Since 0.4.3 the grid centres a cell on the object
/// (`Layout::centred_on`), so those moves change only the distance to the walls (measured:
/// all four -0.0715). What is left is where the hand falls relative to the cells: moved alone
/// by 1/4, 1/2 and 3/4 of a cell, each less that share of what a whole cell's move does (the
/// move's own physics, +0.047 N m/m here), it gives the unmoved run's value to within 1.4%
/// (measured -0.0722, -0.0715, -0.0725 against -0.0715). Required: the whole scene's sub-cell
/// moves within 0.5% of the unmoved run, and the hand's placements, so detrended, within 3%.
#[test]
fn a_sub_cell_shift_leaves_the_moment_of_record_alone() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(root.join("examples/scenes/unequal_finger_speeds.json"))
        .expect("scene");
    let base = sim::scene::parse_spec(&text).expect("scene JSON");
    let h = 0.005;
    let at = |spec: sim::scene::SceneSpec| {
        let mut spec = spec;
        spec.fluid.spacing = h;
        spec.numerics.method = sim::scene::spec::Method::Grid;
        spec.numerics.cfl = Some(0.5);
        run(sim::Scene::check(&spec).expect("valid scene")).mean_moment_z
    };
    let unmoved = at(base.clone());
    let scene: Vec<f64> = [0.25, 0.5]
        .map(|q| at(sim::study::translated(&base, [q * h, q * h])))
        .to_vec();
    let hand: Vec<f64> = [0.25, 0.5, 0.75, 1.0]
        .map(|q| at(sim::study::hand_translated(&base, [q * h, q * h])))
        .to_vec();
    let trend = hand[3] - unmoved;
    let detrended: Vec<f64> = [0.25, 0.5, 0.75]
        .iter()
        .zip(&hand)
        .map(|(q, m)| m - q * trend)
        .collect();
    let off = |v: &[f64]| {
        v.iter()
            .map(|m| (m / unmoved - 1.0).abs())
            .fold(0.0, f64::max)
    };
    println!(
        "unmoved {unmoved:.5}; the scene moved by 1/4 and 1/2 of a cell {scene:?} ({:.4}); the \
         hand alone by 1/4, 1/2, 3/4 and 1 {hand:?}, detrended {detrended:?} ({:.4})",
        off(&scene),
        off(&detrended)
    );
    assert!(off(&scene) <= 0.005, "{scene:?} against {unmoved}");
    assert!(off(&detrended) <= 0.03, "{detrended:?} against {unmoved}");
}

/// The moment of record (the immersed-boundary forcing) carries the band's tangential pull on
/// the water besides the pressure; `diagnostics.pressure_mean_moment_z` is the pressure's
/// alone, a volume integral over the smoothed body. On a circle the pressure acts through the
/// centre: a circle of the `preshape` dataset (its sample 3, at `standard`) gets 5.4e-3 N m/m
/// from the forcing and 1.0e-4 from the pressure since 0.4.3, the grid centred on the circle
/// (4.7e-3 and 1.1e-4 before; the dataset's circles: a median 3.3e-3 from the forcing). On a
/// square, the approach sample, the two are -0.1801 and -0.1764 (2.1%; -0.1803 and -0.1779).
/// Required: on the circle the pressure's under 5% of the record's (and the record over
/// 1e-3), on the square within 5% of it.
#[test]
fn the_pressure_alone_gives_a_circle_almost_no_moment() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let at_standard = |name: &str| {
        let text = std::fs::read_to_string(root.join("examples/scenes").join(name)).expect("scene");
        let mut spec = sim::scene::parse_spec(&text).expect("scene JSON");
        spec.preset = Some(sim::scene::Preset::Standard);
        spec.numerics.method = sim::scene::spec::Method::Grid;
        let r = run(sim::Scene::check(&spec).expect("valid scene"));
        let p = r
            .diagnostics
            .pressure_mean_moment_z
            .expect("a fixed object's");
        println!("{name}: record {} pressure {p}", r.mean_moment_z);
        (r.mean_moment_z, p)
    };
    let (record, pressure) = at_standard("study_circle_sample_3.json");
    assert!(record.abs() > 1e-3, "{record}");
    assert!(
        pressure.abs() < 0.05 * record.abs(),
        "{pressure} vs {record}"
    );
    let (record, pressure) = at_standard("study_approach_sample_2.json");
    assert!(
        (pressure / record - 1.0).abs() < 0.05,
        "{pressure} vs {record}"
    );
}

/// Serial and parallel runs give the same numbers bit for bit. At 5 mm cells the pressure
/// solver's sweeps and sums take their parallel paths.
#[test]
fn serial_and_parallel_grid_runs_agree_bit_for_bit() {
    let go = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| {
                run(grid(|s| {
                    s.preset = Some(sim::scene::Preset::Standard);
                    s.duration_s = 0.03;
                }))
            })
    };
    let (a, b) = (go(1), go(2));
    assert_eq!(a.series, b.series);
    assert_eq!(a.cell_moments, b.cell_moments);
    assert_eq!(
        a.diagnostics.reaction_moment_z,
        b.diagnostics.reaction_moment_z
    );
}

/// Every field of the result is there and finite; the effects name the grid's physics and
/// only that; the run ends at the physical contact gap, the same instant at every resolution.
#[test]
fn grid_result_keeps_the_contract_and_contact_is_physical() {
    // The example's resolution written out instead of named by its preset: the same run.
    let coarse = run(grid(|s| {
        s.preset = None;
        s.fluid.spacing = 0.01;
        s.numerics.cfl = None;
    }));
    let fine = run(grid(|s| s.preset = Some(sim::scene::Preset::Standard)));
    for r in [&coarse, &fine] {
        assert!(r.all_finite());
        assert_eq!(r.cell_moments.len(), 16);
        assert_eq!(r.series.t.len(), r.series.moment_z.len());
        assert!(r.diagnostics.stable);
        assert!(r.diagnostics.max_density_deviation < 1e-6, "volume error");
        let gap = r.diagnostics.final_gap.expect("gap");
        assert!(gap <= sim::scene::DEFAULT_CONTACT_GAP_M);
        for e in ["gravity", "free_surface", "rigid_body", "laminar_viscosity"] {
            assert!(!r.effects.iter().any(|x| x == e), "{e} ran");
        }
        assert!(r.effects.iter().any(|x| x == "pressure_projection"));
    }
    // That 1 cm cell at the grid's CFL is `fast`'s (since 0.4.5 a run at a cell and CFL the
    // study measured reports that error without a preset too).
    let fast = sim::scene::Preset::Fast.error(Method::Grid);
    assert_eq!(coarse.resolution.preset, None);
    assert_eq!(coarse.resolution.preset_error.as_ref(), Some(&fast));
    assert_eq!(
        fine.resolution.preset_error,
        Some(sim::scene::Preset::Standard.error(Method::Grid))
    );
    let (a, b) = (
        coarse.contact_time_s.expect("contact"),
        fine.contact_time_s.expect("contact"),
    );
    // Contact is checked each step, and steps shorten near contact so that none carries the
    // fingers past it by more than a quarter of a step (about 6 ms at 1 cm): the two runs
    // agree within that.
    assert!((a - b).abs() <= 0.006, "{a} vs {b}");
}

/// What the grid cannot carry is refused naming `numerics.method`; fingers under two cells
/// are refused naming `hand.thickness`.
#[test]
fn grid_refuses_what_it_cannot_carry() {
    let refused = |f: &dyn Fn(&mut SceneSpec), field: &str| {
        let mut spec = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
        spec.numerics.method = Method::Grid;
        f(&mut spec);
        match sim::Scene::check(&spec) {
            Err(e) => assert_eq!(e.field, field, "{e}"),
            Ok(_) => panic!("accepted; expected a refusal naming {field}"),
        }
    };
    refused(&|s| s.fluid.fill_height = Some(0.8), "numerics.method");
    refused(
        &|s| s.fluid.region = Some([0.0, 0.0, 0.3, 0.6]),
        "numerics.method",
    );
    let springs = sim::scene::spec::ComplianceSpec {
        stiffness: 1000.0,
        damping: 1.0,
    };
    refused(
        &|s| s.object.as_mut().expect("object").compliance = Some(springs.clone()),
        "numerics.method",
    );
    refused(
        &|s| s.hand.as_mut().expect("hand").compliance = Some(springs.clone()),
        "numerics.method",
    );
    refused(&|s| s.fluid.spacing = 0.02, "hand.thickness");
}

/// A scene that names no method runs `auto` (contract section 2, since 0.4.0): the grid on a
/// fully immersed scene with rigid bodies, SPH where only it carries the scene (a free surface,
/// a compliant object, flexible fingers, fingers under two grid cells), each with its reason in
/// the checked scene and the result; a named method is kept; the proof's scene names the
/// method that ran, and `auto` is what an unnamed method reads back as.
#[test]
fn auto_runs_the_grid_unless_the_scene_needs_sph() {
    let checked = |f: &dyn Fn(&mut SceneSpec)| {
        let mut spec = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
        f(&mut spec);
        sim::Scene::check(&spec).expect("valid")
    };
    let plain = checked(&|_| {});
    assert_eq!(plain.numerics.method, Method::Grid);
    assert!(
        plain.method_reason.starts_with("auto: grid"),
        "{}",
        plain.method_reason
    );
    let springs = sim::scene::spec::ComplianceSpec {
        stiffness: 1000.0,
        damping: 1.0,
    };
    let needs_sph: [(&dyn Fn(&mut SceneSpec), &str); 5] = [
        (&|s| s.fluid.fill_height = Some(0.8), "free surface"),
        (
            &|s| s.fluid.region = Some([0.0, 0.0, 0.3, 0.6]),
            "free surface",
        ),
        (
            &|s| s.object.as_mut().expect("object").compliance = Some(springs.clone()),
            "compliant object",
        ),
        (
            &|s| s.hand.as_mut().expect("hand").compliance = Some(springs.clone()),
            "flexible fingers",
        ),
        (&|s| s.fluid.spacing = 0.02, "thinner than two grid cells"),
    ];
    for (f, why) in needs_sph {
        let scene = checked(f);
        assert_eq!(scene.numerics.method, Method::Sph, "{why}");
        assert!(
            scene.method_reason.contains(why),
            "{why}: {}",
            scene.method_reason
        );
    }
    // A named method is kept, whatever auto would pick.
    let named = checked(&|s| s.numerics.method = Method::Sph);
    assert_eq!(named.numerics.method, Method::Sph);
    assert!(
        named.method_reason.starts_with("named"),
        "{}",
        named.method_reason
    );
    // The scene as written back: `auto` is left out, the proof's scene names what ran.
    let spec = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
    assert_eq!(spec.numerics.method, Method::Auto);
    let text = serde_json::to_string(&spec).expect("serialises");
    assert!(!text.contains("\"method\""), "{text}");
    let back: SceneSpec = serde_json::from_str(&text).expect("reads back");
    assert_eq!(back.numerics.method, Method::Auto);
    assert_eq!(
        spec.with_resolution_written_out().numerics.method,
        Method::Grid
    );
    // The result says which method ran and why.
    let r = run(checked(&|s| s.preset = Some(sim::scene::Preset::Fast)));
    assert_eq!(r.resolution.method, "grid");
    assert_eq!(r.resolution.method_reason, plain.method_reason);
}

fn check_outcome(name: &str, scene: sim::Scene) -> Result<SimResult, SimError> {
    let r = sim::start(scene).and_then(|mut s| s.run(|_| {}));
    match &r {
        Ok(res) if res.end_reason == EndReason::Unstable => {
            assert!(res.all_finite(), "{name}: non-finite numbers");
            assert!(
                !res.diagnostics.stable,
                "{name}: an unstable end marked stable"
            );
            let i = res
                .diagnostics
                .instability
                .as_ref()
                .expect("the instability");
            assert!(i.time_s.is_finite() && !i.what.is_empty(), "{name}: {i:?}");
            println!("{name}: ended unstable: {i:?}");
        }
        Ok(res) => {
            assert!(res.all_finite(), "{name}: non-finite numbers");
            assert!(res.diagnostics.stable, "{name}: not stable");
            assert!(res.diagnostics.max_density_deviation < 1e-6, "{name}");
            println!(
                "{name}: {:?} at {:.3} s, {} steps, M = {:.4}, max speed {:.3} m/s",
                res.end_reason, res.sim_time_s, res.steps, res.moment_z, res.diagnostics.max_speed
            );
        }
        Err(SimError::Unstable(i)) => {
            assert!(
                i.time_s.is_finite() && i.position.is_finite(),
                "{name}: {i}"
            );
            println!("{name}: stopped: {i}");
        }
        Err(SimError::Scene(e)) => {
            assert!(!e.field.is_empty(), "{name}: {e}");
            println!("{name}: refused: {e}");
        }
        Err(e @ SimError::Stopped { .. }) => panic!("{name}: nothing stops this run: {e}"),
    }
    r
}

/// The gap between the hand and the object at the start of a scene (m).
fn start_gap(scene: &sim::Scene) -> f64 {
    let hand = scene.hand.as_ref().expect("hand");
    let outline = hand.outline(scene.spacing);
    sim::contact::gap(scene, &outline, &hand.links_at(0.0)).expect("gap")
}

/// A fingertip 1.5 cells (1.5 cm) from the object at the start, the contact gap set below it:
/// the squeeze flow in a gap of 1.5 cells runs to contact finite and stable.
#[test]
fn grid_fingertip_one_and_a_half_cells_from_the_object() {
    let near = |a: f64| {
        grid(move |s| {
            s.numerics.contact_gap_m = 0.003;
            s.hand.as_mut().expect("hand").joints_deg = [a, -55.0, -a, 55.0];
        })
    };
    // Close the base joints until the start gap is 1.5 cells.
    let mut a = 55.0;
    while start_gap(&near(a)) > 0.015 {
        a -= 0.1;
    }
    let scene = near(a);
    println!(
        "base joints at {a:.1} deg: start gap {:.4} m",
        start_gap(&scene)
    );
    let r = check_outcome("near contact", scene).expect("runs");
    assert_eq!(r.end_reason, EndReason::Contact);
}

/// Fingers ten times faster (4 rad/s): the time step follows the flow and the run stays
/// finite and stable.
#[test]
fn grid_fingers_ten_times_faster() {
    let r = check_outcome(
        "10x faster",
        grid(|s| {
            s.hand.as_mut().expect("hand").joint_speeds_rad_s = [-4.0, 0.0, 4.0, 0.0];
        }),
    )
    .expect("runs");
    assert_eq!(r.end_reason, EndReason::Contact);
}

/// Fingers exactly two cells thick (2 cm at 1 cm cells).
#[test]
fn grid_fingers_two_cells_thick() {
    check_outcome(
        "two cells thick",
        grid(|s| s.hand.as_mut().expect("hand").thickness = 0.02),
    )
    .expect("runs");
}

/// A fingertip that meets a flat face at an angle (a scene of the approach dataset): the gap
/// closes at about half the hand's fastest point speed, so a landing step cut to the room left
/// at that speed covers about half of it. When the next step could grow only from the cut one,
/// the steps shrank geometrically towards contact (37 of 76 under 0.1 ms, down to 1e-12 s),
/// and the blend's impulsive pressure, which goes as 1 / dt, gave moments of 2e6 N m/m (3.5x
/// wrong mean moments in other scenes). Now it lands in a few steps of at least a quarter of the
/// planned one, its moment bounded.
#[test]
fn landing_at_an_angle_takes_no_vanishing_steps() {
    let spec = sim::scene::parse_spec(include_str!("../scenes/hard/landing_at_an_angle.json"))
        .expect("parses");
    let r = check_outcome(
        "landing at an angle",
        sim::Scene::check(&spec).expect("valid"),
    )
    .expect("runs");
    assert_eq!(r.end_reason, EndReason::Contact);
    let t = &r.series.t;
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    assert!(
        r.diagnostics.min_dt >= 0.1 * median,
        "shortest step {:.2e} s against a median of {median:.2e} s",
        r.diagnostics.min_dt
    );
    let end = t[t.len() - 1];
    let largest = |late: bool| {
        t.iter()
            .zip(&r.series.moment_z)
            .filter(|(t, _)| (**t > 0.9 * end) == late)
            .map(|(_, m)| m.abs())
            .fold(0.0, f64::max)
    };
    assert!(
        largest(true) <= 5.0 * largest(false),
        "moment in the last tenth {:.3e} against {:.3e} before",
        largest(true),
        largest(false)
    );
}

/// A 20 s run: the fingers open slowly and never touch; the water keeps moving finite.
#[test]
fn grid_twenty_second_run() {
    let r = check_outcome(
        "20 s",
        grid(|s| {
            s.duration_s = 20.0;
            s.numerics.moment_window_s = 0.5;
            s.hand.as_mut().expect("hand").joint_speeds_rad_s = [0.01, 0.0, -0.01, 0.0];
        }),
    )
    .expect("runs");
    assert_eq!(r.end_reason, EndReason::MaxTime);
    assert!((r.sim_time_s - 20.0).abs() < 1e-9);
}

/// A light free circle (a tenth of the water's density) in water accelerated by a uniform body
/// force `g` that acts on the water only. The water's pressure gradient `rho g` pushes the
/// circle with `-rho_f A g`, and the circle's added mass slows it: from rest
/// `a = -g rho_f / (rho_b + C_a rho_f)`. Unbounded, `C_a = 1`; inside a concentric cylinder of
/// radius `R`, `C_a = (R^2 + r^2) / (R^2 - r^2)` (the square tank lies between its inscribed and
/// circumscribed circles, so `C_a` is between 1.041 and 1.083 here), giving `|v(0.1 s)|` between
/// 0.0845 and 0.0876 m/s. A coupling that missed the water's reaction would give ten times that
/// (or blow up: the added mass is ten times the body's). Measured 0.0801 at 1 cm and 0.0820 at
/// 5 mm since 0.4.3, the grid centred on the circle (0.0799 and 0.0826 before; 0.0778 and
/// 0.0813 when the step was capped at 5 ms): first order from below (the smeared boundary), as
/// BDIM's zeroth order form is.
#[test]
fn light_free_circle_accelerates_with_its_added_mass() {
    let g = 1.0;
    let speed = |spacing: f64| {
        let scene = grid(|s| {
            s.hand = None;
            s.preset = None;
            s.fluid.spacing = spacing;
            s.numerics.cfl = Some(0.5);
            s.duration_s = 0.1;
            s.fluid.body_force = Some([0.0, g]);
            let mut o = common::circle_object();
            o.center = [0.5, 0.5];
            o.motion = sim::scene::Motion::Free;
            o.density = Some(100.0);
            s.object = Some(o);
        });
        let r = check_outcome("light circle", scene).expect("runs");
        let v = r.velocity.as_ref().expect("free object velocity").linear;
        assert!(v[0].abs() < 1e-6, "sideways {}", v[0]);
        -v[1]
    };
    let bound = |ca: f64| g / (0.1 + ca) * 0.1;
    let (lo, hi) = (bound(1.083), bound(1.041));
    let (coarse, fine) = (speed(0.01), speed(0.005));
    println!(
        "light circle: |v| = {coarse:.5} (1 cm), {fine:.5} (5 mm); confined ideal {lo:.4}-{hi:.4}"
    );
    assert!(
        coarse < fine && fine < hi,
        "not converging from below: {coarse}, {fine}"
    );
    assert!(fine >= 0.95 * lo, "{fine} vs {lo}");
}

/// The tilted pinch turns a free, neutrally buoyant square clockwise, as it pushes the fixed
/// square with a clockwise moment; the run stays finite and stable.
#[test]
fn free_square_turns_under_the_tilted_pinch_on_the_grid() {
    let fixed = run(grid(tilted));
    let free = check_outcome(
        "free tilted",
        grid(|s| {
            tilted(s);
            s.object.as_mut().expect("object").motion = sim::scene::Motion::Free;
        }),
    )
    .expect("runs");
    let turn = free.pose.as_ref().expect("pose").angle_deg;
    println!(
        "fixed M = {:.4}, free square turned {turn:.3} deg",
        fixed.moment_z
    );
    assert!(fixed.angular_impulse_z < 0.0);
    assert!(turn < 0.0, "{turn}");
    assert!(free.effects.iter().any(|e| e == "rigid_body"));
    assert_eq!(free.series.pose_t.len(), free.series.angle_deg.len());
}

/// A very light free square (a hundredth of the water's density) under the pinch: the
/// added-mass correction keeps the coupling stable, and the run ends in a finite, stable
/// result (measured: it is pushed away and drifts to `max_time`).
#[test]
fn very_light_free_square_stays_stable_on_the_grid() {
    let r = check_outcome(
        "very light free square",
        grid(|s| {
            tilted(s);
            let o = s.object.as_mut().expect("object");
            o.motion = sim::scene::Motion::Free;
            o.density = Some(10.0);
        }),
    )
    .expect("runs to a result");
    assert!(r.pose.is_some());
}

/// Every preset of both methods reports the finite error its committed study measured, and
/// names where.
/// The errors every result reports in `resolution.preset_error` are the committed studies'
/// numbers, not copies that drift from them, to the three decimals the constants keep: for the
/// grid, the largest over the study's scenes (`docs/accuracy/convergence/`, every run against
/// the Richardson estimate in space, time and placement) of the runs at the preset's cell and
/// CFL, the scene as given and with its hand moved by 1/4, 1/2 and 3/4 of a cell (each less
/// its share of a whole cell's move; since 0.4.3 the grid centres a cell on the object), with
/// the largest uncertainty of the estimates; for SPH, the larger over the two comparisons
/// (`docs/accuracy/both*/accuracy.json`, against the finest grid run) of the ladder's run at
/// the preset's spacing. Rerunning a study and forgetting the constants fails here.
#[test]
fn every_preset_reports_the_error_its_study_measured() {
    // A reported error agrees with its study's (mean moment, end window) to the constants'
    // three decimals, and says what it was measured against.
    let agrees = |what: &str, e: &sim::result::PresetError, mean: f64, end: f64| {
        let (m, z) = (e.mean_moment_rel_error, e.moment_z_rel_error);
        println!("{what}: studies {mean:.4} / {end:.4}, reported {m} / {z}");
        assert!(
            (m - mean).abs() <= 5e-4 && (z - end).abs() <= 5e-4,
            "{what}: reported ({m}, {z}), the studies say ({mean:.4}, {end:.4})"
        );
        assert!(!e.measured_against.is_empty());
    };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let read = |d: &str, f: &str| -> serde_json::Value {
        let text = std::fs::read_to_string(root.join(d).join(f)).expect("study committed");
        serde_json::from_str(&text).expect("study JSON")
    };
    let num = |v: &serde_json::Value| v.as_f64().expect("number");
    let studies: Vec<serde_json::Value> = ["docs/accuracy/both", "docs/accuracy/both-tilted"]
        .iter()
        .map(|d| read(d, "accuracy.json"))
        .collect();
    let convergence = read("docs/accuracy/convergence", "convergence.json");
    let scenes = convergence.as_array().expect("one report per scene");
    assert!(scenes.len() >= 4, "{} scenes", scenes.len());
    for m in Method::ALL {
        for p in sim::scene::Preset::ALL {
            let e = p.error(m);
            let (spacing, cfl) = p.settings_for(m);
            let (mut mean, mut end, mut uncertainty) = (0.0_f64, 0.0_f64, 0.0_f64);
            if m == Method::Grid {
                // Against the study's estimates, the largest over its scenes and over each
                // scene's placements within a cell.
                for sc in scenes {
                    let rows: Vec<&serde_json::Value> = sc["rows"]
                        .as_array()
                        .expect("rows")
                        .iter()
                        .filter(|r| {
                            (num(&r["spacing"]) - spacing).abs() < 1e-9
                                && (num(&r["cfl"]) - cfl).abs() < 1e-9
                        })
                        .collect();
                    assert!(
                        rows.len() >= 4,
                        "grid {}: {} placements",
                        p.name(),
                        rows.len()
                    );
                    for row in rows {
                        mean = mean.max(num(&row["rel_error"]));
                        end = end.max(num(&row["rel_error_end"]));
                    }
                    let est = &sc["estimate"];
                    uncertainty =
                        uncertainty.max(num(&est["uncertainty"]) / num(&est["value"]).abs());
                }
                let u = e
                    .reference_uncertainty
                    .expect("the grid's reference has one");
                assert!((u - uncertainty).abs() <= 5e-4, "{u} vs {uncertainty}");
                assert_eq!(e.source, sim::scene::GRID_STUDY);
            } else {
                for study in &studies {
                    let row = study["rows"]
                        .as_array()
                        .expect("rows")
                        .iter()
                        .find(|r| {
                            r["method"] == m.name()
                                && r["ladder"] == true
                                && (num(&r["spacing"]) - spacing).abs() < 1e-9
                        })
                        .unwrap_or_else(|| panic!("{} {} not in the study", m.name(), p.name()));
                    mean = mean.max(num(&row["rel_error_mean"]));
                    end = end.max(num(&row["rel_error"]));
                }
                assert!(e.source.contains("docs/accuracy/both"));
                assert!(e.reference_uncertainty.is_none());
            }
            agrees(&format!("{} {}", m.name(), p.name()), &e, mean, end);
        }
    }
    // Every cell the study ran with its placements (since 0.4.5 a grid run at one of them
    // without a preset reports its error too): the same largest error over scenes and
    // placements; no other cell or CFL claims one.
    let mut placed: Vec<f64> = Vec::new();
    for r in scenes[0]["rows"].as_array().expect("rows") {
        let (spacing, cfl) = (num(&r["spacing"]), num(&r["cfl"]));
        if num(&r["offset"]) != 0.0 && !placed.iter().any(|s| (s - spacing).abs() < 1e-12) {
            assert_eq!(
                cfl,
                sim::scene::GRID_MEASURED_CFL,
                "placements at CFL {cfl}"
            );
            placed.push(spacing);
        }
    }
    let claimed: Vec<f64> = sim::scene::grid_measured_cells().collect();
    assert_eq!(
        claimed.len(),
        placed.len(),
        "{claimed:?} vs the study's {placed:?}"
    );
    for spacing in placed {
        let cfl = sim::scene::GRID_MEASURED_CFL;
        let e = sim::scene::grid_measured_error(spacing, cfl)
            .unwrap_or_else(|| panic!("the study's cell {spacing} m has no error"));
        let (mut mean, mut end) = (0.0_f64, 0.0_f64);
        for sc in scenes {
            for r in sc["rows"].as_array().expect("rows") {
                if (num(&r["spacing"]) - spacing).abs() < 1e-9 && num(&r["cfl"]) == cfl {
                    mean = mean.max(num(&r["rel_error"]));
                    end = end.max(num(&r["rel_error_end"]));
                }
            }
        }
        agrees(&format!("grid cell {spacing} m"), &e, mean, end);
        assert!(sim::scene::grid_measured_error(spacing, 0.25).is_none());
        assert!(sim::scene::grid_measured_error(spacing * 1.1, cfl).is_none());
    }
    // SPH with a free surface (since 0.4.1): the dipping study's ladder at the preset's
    // spacing against its finest run. The ladder's rows share the first row's CFL; the
    // time-step runs after them do not.
    let dipping = read("docs/accuracy/dipping", "accuracy.json");
    let rows = dipping["rows"].as_array().expect("rows");
    let ladder_cfl = num(&rows[0]["cfl"]);
    let ladder: Vec<&serde_json::Value> = rows
        .iter()
        .filter(|r| (num(&r["cfl"]) - ladder_cfl).abs() < 1e-12)
        .collect();
    let finest = ladder
        .iter()
        .map(|r| num(&r["spacing"]))
        .fold(f64::INFINITY, f64::min);
    for p in sim::scene::Preset::ALL {
        let e = p.free_surface_error();
        let (spacing, _) = p.settings_for(Method::Sph);
        assert!(
            spacing > finest + 1e-9,
            "{} is the reference itself",
            p.name()
        );
        let row = ladder
            .iter()
            .find(|r| (num(&r["spacing"]) - spacing).abs() < 1e-9)
            .unwrap_or_else(|| panic!("sph {} not in the dipping study", p.name()));
        let (mean, end) = (num(&row["rel_error_mean"]), num(&row["rel_error"]));
        agrees(
            &format!("sph {} with a free surface", p.name()),
            &e,
            mean,
            end,
        );
        assert_eq!(e.source, sim::scene::SPH_FREE_SURFACE_STUDY);
    }
}

/// `moment_window_s` is a measurement (the window `moment_z` averages over), not a setting of
/// the physics: a quarter of the window leaves the steps and the mean moment of the tilted
/// pinch unchanged. (When the step was capped at a tenth of the window, a quarter of the window
/// moved the unequal-speed pinch's mean moment at 5 mm cells by 26%.)
#[test]
fn moment_window_does_not_change_the_flow() {
    let mean = |r: &SimResult| r.mean_moment_z;
    let a = run(grid(tilted));
    let b = run(grid(|s| {
        tilted(s);
        s.numerics.moment_window_s = 0.0125;
    }));
    println!(
        "window 0.05 s: {} steps, mean {:.6}, moment_z {:.6}; window 0.0125 s: {} steps, mean {:.6}, moment_z {:.6}",
        a.steps, mean(&a), a.moment_z, b.steps, mean(&b), b.moment_z
    );
    assert_eq!(a.steps, b.steps);
    assert_eq!(mean(&a), mean(&b));
    assert_eq!(a.series.moment_z, b.series.moment_z);
}
