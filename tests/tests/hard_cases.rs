//! Hard cases (issue 4): each scene either runs to a result whose every number is finite, whose
//! `stable` flag tells the truth and whose density stays within the case's own bound, or is
//! refused / stopped with an error that names the field, or the step, time and place. Never
//! silent garbage.

mod common;

use common::example;
use sim::scene::SceneSpec;
use sim::{SimError, Simulation};

/// A hard case that returns a result must be finite, with a positive time step, and its
/// `stable` flag must say what its diagnostics say (density within 3% of rest and Mach number
/// under 0.2; docs/scenes.md, the result's fields), so an unstable result is never reported as
/// a good one. Each case then asserts its own bound on the density (docs/hard-cases.md), all
/// far inside the 20% at which the simulator stops a run itself.
fn check_outcome(name: &str, scene: sim::Scene) -> Result<sim::SimResult, SimError> {
    let r = Simulation::new(scene).and_then(|mut s| s.run(|_| {}));
    match &r {
        Ok(res) => {
            assert!(res.all_finite(), "{name}: non-finite numbers");
            let d = &res.diagnostics;
            println!(
                "{name}: density deviation {:.4}, Mach {:.3}, stable {}",
                d.max_density_deviation, d.max_mach, d.stable
            );
            assert_eq!(
                d.stable,
                d.instability.is_none() && d.max_density_deviation <= 0.03 && d.max_mach <= 0.2,
                "{name}: the stable flag disagrees with the diagnostics"
            );
            assert_eq!(
                res.end_reason == sim::result::EndReason::Unstable,
                d.instability.is_some(),
                "{name}: an instability is reported exactly when the run ended on one"
            );
            assert!(res.diagnostics.min_dt > 0.0, "{name}: time step collapsed");
        }
        Err(SimError::Unstable(i)) => {
            assert!(
                i.time_s.is_finite() && i.position.is_finite(),
                "{name}: {i}"
            );
            assert!(!i.what.is_empty());
        }
        Err(SimError::Scene(e)) => assert!(!e.field.is_empty(), "{name}: {e}"),
        Err(e @ SimError::Stopped { .. }) => panic!("{name}: nothing stops this run: {e}"),
    }
    r
}

fn scene(f: impl FnOnce(&mut SceneSpec)) -> sim::Scene {
    example(f)
}

/// Fingers closing ten times faster than the default (4 rad/s): the automatic sound speed
/// follows the hand, so the run stays weakly compressible and ends at contact.
#[test]
fn fingers_ten_times_faster() {
    let r = check_outcome(
        "fast fingers",
        scene(|s| s.hand.as_mut().expect("hand").joint_speeds_rad_s = [-4.0, 0.0, 4.0, 0.0]),
    )
    .expect("runs");
    assert_eq!(r.end_reason, sim::result::EndReason::Contact);
    assert!(r.diagnostics.max_density_deviation < 0.05);
}

/// A fingertip starting about 1.5 spacings from the object: contact comes within a few steps
/// and the result is finite.
#[test]
fn finger_starting_next_to_the_object() {
    let r = check_outcome(
        "near contact",
        scene(|s| {
            s.preset = None;
            s.fluid.spacing = 0.01;
            // 1.5 cm: inside the default contact gap (2 cm), so the gap is set below it.
            s.numerics.contact_gap_m = 0.005;
            s.object.as_mut().expect("object").center = [0.52, 0.4];
        }),
    )
    .expect("runs");
    assert_eq!(r.end_reason, sim::result::EndReason::Contact);
    assert!(r.contact_time_s.expect("contact") < 0.2);
    // The water squeezed out of a 1.5-spacing gap reaches Mach 0.13; the density strays 3.4%
    // from rest, just past the 3% of `stable`, and the result says so: bounded, and marked.
    assert!(r.diagnostics.max_density_deviation < 0.05);
}

/// A very stiff equation of state (c0 = 1000 x the hand's speed): many more, smaller steps,
/// and the density stays within 0.1% of rest.
#[test]
fn very_stiff_equation_of_state() {
    let r = check_outcome(
        "stiff EOS",
        scene(|s| {
            s.numerics.sound_speed_factor = 1000.0;
            s.duration_s = 0.05;
        }),
    )
    .expect("runs");
    assert!(r.diagnostics.max_density_deviation < 1e-3);
}

/// A run ten times longer than the default (20 s of a hand opening away from the object):
/// the state stays finite and quiet, and the time step does not collapse.
#[test]
fn run_ten_times_longer() {
    let r = check_outcome(
        "long run",
        scene(|s| {
            s.duration_s = 20.0;
            s.numerics.sound_speed = Some(2.0);
            let h = s.hand.as_mut().expect("hand");
            h.joint_speeds_rad_s = [0.01, 0.0, -0.01, 0.0];
        }),
    )
    .expect("runs");
    assert_eq!(r.end_reason, sim::result::EndReason::MaxTime);
    assert!(r.diagnostics.max_density_deviation < 0.01);
}

/// A small object at coarse resolution: two spacings across is accepted and runs; less is
/// refused naming the object.
#[test]
fn small_object_at_coarse_resolution() {
    let small = |w: f64| {
        sim::Scene::check(&{
            let mut s = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
            s.numerics.method = sim::scene::Method::Sph;
            s.preset = Some(sim::scene::Preset::Fast);
            s.duration_s = 0.3;
            let o = s.object.as_mut().expect("object");
            o.width = Some(w);
            o.height = Some(w);
            o.center = [0.5, 0.45];
            s
        })
    };
    let r =
        check_outcome("small object", small(0.04).expect("two spacings is enough")).expect("runs");
    assert!(r.diagnostics.stable, "measured 1.1% density deviation");
    let e = small(0.03).expect_err("1.5 spacings is refused");
    assert_eq!(e.field, "object");
}

/// Fingers exactly one spacing thick (the thinnest accepted) keep the fluid out: at no step is a
/// fluid particle inside a finger's outline (until 0.4.0 only the last step was looked at, and a
/// particle that leaked through and out the other side would have passed).
#[test]
fn thin_fingers_keep_the_fluid_out() {
    let dx = 0.015;
    let sc = scene(|s| {
        s.preset = None;
        s.fluid.spacing = dx;
        s.hand.as_mut().expect("hand").thickness = dx;
    });
    let hand = sc.hand.clone().expect("hand");
    let mut sim = Simulation::new(sc).expect("builds");
    let mut deepest: f64 = 0.0;
    let r = sim
        .run(|s| {
            let links = hand.links_at(s.time());
            for p in &s.fluid().pos {
                deepest = deepest.max(-sim::hand::hand_sdf(&hand, &links, *p));
            }
        })
        .expect("runs");
    assert!(r.all_finite());
    assert!(r.diagnostics.stable, "{:?}", r.diagnostics);
    println!(
        "deepest fluid particle inside a finger: {:.4} spacings",
        deepest / dx
    );
    assert!(
        deepest <= 0.0,
        "a fluid particle {:.4} spacings inside a finger",
        deepest / dx
    );
    let thicker = sim::Scene::check(&{
        let mut s = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
        s.fluid.spacing = 0.015;
        s.hand.as_mut().expect("hand").thickness = 0.01;
        s
    });
    assert_eq!(
        thicker.expect_err("thinner than a spacing").field,
        "hand.thickness"
    );
}

/// The stiffest springs accepted (`MAX_STIFFNESS`, undamped) on the object's surface and on
/// both fingertips, over a long run (2 s of fingers opening, no contact): the implicit spring
/// update keeps every number finite and the density within bound; the deformation is what
/// such stiff springs allow, under a micrometre.
#[test]
fn stiffest_springs_stay_stable_over_a_long_run() {
    let stiff = sim::scene::spec::ComplianceSpec {
        stiffness: sim::scene::MAX_STIFFNESS,
        damping: 0.0,
    };
    let r = check_outcome(
        "stiffest springs",
        scene(|s| {
            s.duration_s = 2.0;
            let h = s.hand.as_mut().expect("hand");
            h.joint_speeds_rad_s = [0.2, 0.0, -0.2, 0.0];
            h.compliance = Some(stiff.clone());
            s.object.as_mut().expect("object").compliance = Some(stiff.clone());
        }),
    )
    .expect("runs");
    assert_eq!(r.end_reason, sim::result::EndReason::MaxTime);
    let d = r.deformation.expect("deformation reported");
    assert!(d.max_m.is_finite() && d.max_m < 1e-6, "{d:?}");
    assert!(r.diagnostics.stable);
}

/// A heavy free object sinking onto the tank floor ends the run there with its own end reason,
/// `object_at_wall`, and the result so far (contact with the tank is not modelled): the
/// seconds already simulated are not lost to an error.
#[test]
fn a_free_object_reaching_the_wall_ends_the_run_with_its_result() {
    let r = check_outcome(
        "heavy free object",
        scene(|s| {
            s.fluid.fill_height = Some(0.9);
            s.hand = None;
            s.duration_s = 2.0;
            let o = s.object.as_mut().expect("object");
            o.motion = sim::scene::Motion::Free;
            o.density = Some(5000.0);
            o.center = [0.5, 0.15];
        }),
    )
    .expect("a result");
    assert_eq!(r.end_reason, sim::result::EndReason::ObjectAtWall);
    assert!(r.sim_time_s > 0.0 && r.sim_time_s < 2.0, "{}", r.sim_time_s);
    assert!(r.contact_time_s.is_none());
    let pose = r.pose.as_ref().expect("a free object's pose");
    // It sank: its centre is lower than at the start.
    println!(
        "object at the wall at t = {:.3} s, pose {pose:?}",
        r.sim_time_s
    );
    assert!(pose.center[1] < 0.15);
}

/// Fingers that close past an object they miss meet each other: the run ends there with
/// `fingers_met` and its result, by both methods, when the fingers' kinematics bring them
/// within the contact gap of each other (they are never carried through each other).
#[test]
fn fingers_that_meet_end_the_run_with_their_own_reason() {
    use sim::scene::Method;
    for method in [Method::Sph, Method::Grid] {
        let spec = {
            let mut s = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
            s.preset = Some(sim::scene::Preset::Fast);
            s.numerics.method = method;
            s.object = None;
            s.duration_s = 4.0;
            s
        };
        let scene = sim::Scene::check(&spec).expect("valid");
        let hand = scene.hand.clone().expect("hand");
        let outline = hand.outline(scene.spacing);
        let gap = scene.numerics.contact_gap_m;
        // When the prescribed motion first brings the fingers within the gap.
        let met = (0..=4000)
            .map(|k| 4.0 * k as f64 / 4000.0)
            .find(|t| hand.finger_gap(&outline, &hand.links_at(*t)) <= gap)
            .expect("these fingers meet within 4 s");
        let r = sim::run_spec(&spec, None).expect("a result");
        println!(
            "{}: fingers met at {:.3} s (kinematics {met:.3} s) after {} steps",
            method.name(),
            r.sim_time_s,
            r.steps
        );
        assert_eq!(r.end_reason, sim::result::EndReason::FingersMet);
        assert!(r.contact_time_s.is_none());
        assert!(r.all_finite() && r.diagnostics.stable);
        // It ended at the first step past the meeting, not before and not much after.
        assert!(r.sim_time_s >= met - 1e-3, "{} < {met}", r.sim_time_s);
        assert!(
            r.sim_time_s <= met + 2.0 * r.diagnostics.max_dt.max(1e-3),
            "{} ends long after {met}",
            r.sim_time_s
        );
        assert!(hand.finger_gap(&outline, &hand.links_at(r.sim_time_s)) > -scene.spacing);
    }
}

/// A hand whose fingers start within the contact gap of each other is refused, naming the
/// joints.
#[test]
fn fingers_that_start_touching_are_refused() {
    let mut s = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
    s.object = None;
    if let Some(h) = s.hand.as_mut() {
        h.joints_deg = [10.0, -80.0, -10.0, 80.0];
    }
    let e = sim::Scene::check(&s).expect_err("refused");
    assert_eq!(e.field, "hand.joints_deg", "{e}");
}

/// A run that does go unstable (a sound speed far too low for fingers this fast) ends there
/// with the result of the steps before it (issue 33: never an error that loses it), marked
/// `end_reason: unstable` and `stable: false`, saying when, where and what: the density off
/// rest by more than the 20% at which the run stops, which the diagnostics report too.
#[test]
fn an_unstable_run_ends_in_its_result_with_when_and_where() {
    let r = check_outcome(
        "too soft",
        scene(|s| {
            s.numerics.sound_speed = Some(0.05);
            s.hand.as_mut().expect("hand").joint_speeds_rad_s = [-2.0, 0.0, 2.0, 0.0];
        }),
    )
    .expect("a result, not an error");
    assert_eq!(r.end_reason, sim::result::EndReason::Unstable);
    assert!(!r.diagnostics.stable);
    let i = r.diagnostics.instability.as_ref().expect("the instability");
    println!(
        "ended unstable at step {} (t = {} s): {}",
        i.step, i.time_s, i.what
    );
    assert!(i.step > 0 && i.time_s > 0.0 && i.position.iter().all(|x| x.is_finite()));
    assert!(i.what.contains("density"), "{}", i.what);
    assert!(
        r.diagnostics.max_density_deviation > 0.2,
        "{:?}",
        r.diagnostics
    );
    assert_eq!(
        r.steps, i.step,
        "the result holds the steps before the failing one"
    );
    assert!(r.sim_time_s <= i.time_s && !r.series.t.is_empty());
    assert!(r.contact_time_s.is_none());
}

/// A light free square (density 700, 0.1 m) rising under a body force of 9.81 m/s^2 in a full
/// tank with no hand, with SPH: the sound speed comes from everything that moves the water,
/// here ten times `sqrt(2 |g| H)` over the tank's 1 m (44.3 m/s; it was the 1 m/s floor, and
/// the same scene died at step 11 with the density 20.8% off). Measured at 2 cm: it runs to
/// `object_at_wall` at 0.614 s, density within 0.7%, where the grid at 1 cm ends at 0.662 s;
/// at 1 cm the issue's square of density 300 ends at 0.616 s (the grid 0.639 s), 83 s of wall
/// time, too long for the suite. Required: the run ends at the wall with a stable result, the
/// object risen and rising, and within 15% of the grid's time.
#[test]
fn a_light_square_rises_under_a_body_force_with_sph() {
    let spec = |method: sim::scene::Method, spacing: f64| {
        let mut s = sim::scene::parse_spec(
            r#"{"tank": {"width": 1.0, "height": 1.0},
                "object": {"shape": "rectangle", "width": 0.1, "height": 0.1,
                           "center": [0.5, 0.4], "motion": "free", "density": 700.0},
                "duration_s": 1.0}"#,
        )
        .expect("scene JSON");
        s.fluid.spacing = spacing;
        s.fluid.body_force = Some([0.0, -9.81]);
        s.numerics.method = method;
        sim::Scene::check(&s).expect("valid scene")
    };
    let r = check_outcome("rising square", spec(sim::scene::Method::Sph, 0.02)).expect("runs");
    assert_eq!(r.end_reason, sim::result::EndReason::ObjectAtWall);
    assert!(r.diagnostics.stable, "{:?}", r.diagnostics);
    assert!(
        r.diagnostics.sound_speed >= 10.0 * (2.0f64 * 9.81).sqrt() - 1e-9,
        "{}",
        r.diagnostics.sound_speed
    );
    let pose = r.pose.as_ref().expect("pose");
    let velocity = r.velocity.as_ref().expect("velocity");
    assert!(
        pose.center[1] > 0.85 && velocity.linear[1] > 0.0,
        "{pose:?} {velocity:?}"
    );
    let grid = sim::start(spec(sim::scene::Method::Grid, 0.01))
        .expect("builds")
        .run(|_| {})
        .expect("runs");
    println!("sph {} s, grid {} s", r.sim_time_s, grid.sim_time_s);
    assert!(
        (r.sim_time_s / grid.sim_time_s - 1.0).abs() < 0.15,
        "{} against {}",
        r.sim_time_s,
        grid.sim_time_s
    );
}
