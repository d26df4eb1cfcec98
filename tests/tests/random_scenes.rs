//! Property test (issue 4): random scenes, valid and invalid, either run to a finite result or
//! are refused with an error naming a field (or stopped naming when and where); nothing panics.

use proptest::prelude::*;
use serde_json::{json, Value};
use sim::SimError;

fn object() -> impl Strategy<Value = Value> {
    prop_oneof![
        (
            0.04f64..0.3,
            0.04f64..0.3,
            0.3f64..0.7,
            0.2f64..0.45,
            -180.0f64..180.0,
            1u32..6
        )
            .prop_map(
                |(w, h, x, y, a, c)| json!({"shape": "rectangle", "width": w, "height": h,
                "center": [x, y], "angle_deg": a, "cells_per_face": c})
            ),
        (0.03f64..0.15, 0.3f64..0.7, 0.2f64..0.45, 1u32..40).prop_map(|(r, x, y, c)| json!({
            "shape": "circle", "radius": r, "center": [x, y], "cells": c})),
        (0.05f64..0.15, 3usize..8, 0.3f64..0.7, 0.2f64..0.45).prop_map(|(r, n, x, y)| {
            // A regular polygon, counter-clockwise.
            let v: Vec<Value> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    json!([r * a.cos(), r * a.sin()])
                })
                .collect();
            json!({"shape": "polygon", "vertices": v, "center": [x, y]})
        }),
    ]
}

fn hand() -> impl Strategy<Value = Value> {
    (
        (
            0.3f64..0.7,
            0.65f64..0.8,
            -120.0f64..-60.0,
            0.0f64..0.08,
            -0.1f64..0.1,
        ),
        (0.05f64..0.16, 0.05f64..0.14, 0.02f64..0.05),
        proptest::array::uniform4(-90.0f64..90.0),
        proptest::array::uniform4(-2.0f64..2.0),
        0.0f64..0.1,
    )
        .prop_map(|((x, y, a, w, v), (l1, l2, t), joints, speeds, ramp)| {
            json!({"palm": {"position": [x, y], "approach_deg": a, "width": w, "speed": v},
                   "links": [l1, l2], "thickness": t, "joints_deg": joints,
                   "joint_speeds_rad_s": speeds, "start_ramp_s": ramp})
        })
}

/// One way to break a scene: a JSON pointer and the bad value put there.
fn corruption() -> impl Strategy<Value = Option<(&'static str, Value)>> {
    proptest::option::weighted(
        0.5,
        prop_oneof![
            Just(("/fluid/spacing", json!(-0.01))),
            Just(("/fluid/spacing", json!(0.5))),
            Just(("/fluid/density", json!(1e9))),
            Just(("/tank/width", json!(0.0))),
            Just(("/duration_s", json!(-1.0))),
            Just(("/duration_s", json!("long"))),
            Just(("/fluid/viscosty", json!(0.0))),
            Just(("/object/radius", json!(-0.1))),
            Just(("/object/cells_per_face", json!(0))),
            Just(("/object/center", json!([5.0, 5.0]))),
            Just(("/hand/thickness", json!(0.001))),
            Just(("/hand/joints_deg", json!([400.0, 0.0, 0.0, 0.0]))),
            Just(("/hand/palm/position", json!([0.5, 0.4]))),
            Just(("/hand/palm/speed", json!(8.0))),
            Just(("/numerics/cfl", json!(2.0))),
            Just(("/numerics/kernel", json!("spline"))),
            Just(("/dimension", json!(3))),
        ],
    )
}

fn scene() -> impl Strategy<Value = Value> {
    (
        (0.8f64..1.3, 0.9f64..1.3),
        (0.018f64..0.03, 800.0f64..1200.0),
        proptest::option::of(object()),
        proptest::option::of(hand()),
        0.005f64..0.03,
        corruption(),
        // Both methods and the default: since 0.4.0 a scene naming none runs the grid unless
        // it needs SPH, so the SPH cases are drawn by name.
        prop_oneof![Just(None), Just(Some("sph")), Just(Some("grid"))],
    )
        .prop_map(|((w, h), (dx, rho), obj, hand, dur, bad, method)| {
            let mut s = json!({"tank": {"width": w, "height": h},
                "fluid": {"spacing": dx, "density": rho}, "duration_s": dur,
                "numerics": {}});
            if let Some(m) = method {
                s["numerics"]["method"] = json!(m);
            }
            if let Some(o) = obj {
                s["object"] = o;
            }
            if let Some(hd) = hand {
                s["hand"] = hd;
            }
            if let Some((path, v)) = bad {
                let (parent, key) = path.rsplit_once('/').expect("pointer");
                if let Some(Value::Object(m)) =
                    s.pointer_mut(if parent.is_empty() { "" } else { parent })
                {
                    m.insert(key.to_string(), v);
                }
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_scenes_run_finite_or_are_refused_naming_a_field(s in scene()) {
        match sim::simulate_json(&s.to_string()) {
            Ok(r) => {
                prop_assert!(r.all_finite(), "non-finite result for {s}");
                // A returned result tells the truth about itself: `stable` exactly when the
                // density stayed within 3% of rest and the Mach number under 0.2
                // (docs/hard-cases.md), so a run past the trusted regime that the simulator's
                // 20% stop did not catch is marked, never passed off as a good one. Runs are marked so
                // in about 1 scene in 1,500 here: fingers started within 5 ms (3.0-3.6%) and,
                // with SPH before 0.4.2, palms at 8 m/s (to 7.4%).
                let d = &r.diagnostics;
                prop_assert_eq!(
                    d.stable,
                    d.instability.is_none() && d.max_density_deviation <= 0.03 && d.max_mach <= 0.2,
                    "the stable flag disagrees with {:?} for {}",
                    d,
                    s
                );
            }
            Err(SimError::Scene(e)) => prop_assert!(!e.field.is_empty() && !e.reason.is_empty(), "{e}"),
            Err(SimError::Unstable(i)) => prop_assert!(i.time_s.is_finite(), "{i}"),
            Err(e @ SimError::Stopped { .. }) => prop_assert!(false, "nothing stops this run: {e}"),
        }
    }
}

/// Two scenes the property test drew with SPH that used to end past the trusted regime (the
/// former check, which wanted every returned result stable, failed on them about once in 30
/// runs): fingers started within 4 ms (density 3.5% off rest) and a palm driven at 8 m/s, where
/// particle shifting fed on its own speed and flung the fluid to 5x the palm's speed (7.4%;
/// 0.6% without shifting; issue 33, item 3). Since 0.4.2 (the fill packed before the first
/// step, each shift bounded by the particle's own motion, the hand's hinges filled:
/// `sim::sph::physics::shifting`) both end within the trusted regime, 3% density and Mach 0.2:
/// measured 2.9% and 2.75%, and the palm at 5 m/s 2.1% (at 10 m/s it ends at 3.2%, still
/// `stable: false`). They name SPH: since 0.4.0 a scene that names no method runs the grid.
#[test]
fn captured_scenes_that_left_the_trusted_regime_stay_in_it() {
    let palm = |speed: f64| {
        json!({"duration_s": 0.02352, "fluid": {"density": 886.42, "spacing": 0.02364},
            "hand": {"joint_speeds_rad_s": [0.4456, 0.4592, -0.5860, -0.6157],
                "joints_deg": [18.56, 6.074, -13.43, -63.91], "links": [0.15341, 0.11411],
                "palm": {"approach_deg": -73.31, "position": [0.61928, 0.76223], "speed": speed,
                    "width": 0.03594}, "start_ramp_s": 0.0244, "thickness": 0.03339},
            "numerics": {"method": "sph"}, "tank": {"height": 1.03462, "width": 0.88051}})
    };
    let captured = [
        json!({"duration_s": 0.0121, "fluid": {"density": 1161.76, "spacing": 0.02657},
            "hand": {"joint_speeds_rad_s": [-1.883, -0.231, 1.935, -1.787],
                "joints_deg": [-71.92, -4.655, -86.47, -85.07], "links": [0.13619, 0.05397],
                "palm": {"approach_deg": -66.04, "position": [0.57684, 0.66949], "speed": 0.03736,
                    "width": 0.06995}, "start_ramp_s": 0.00434, "thickness": 0.04875},
            "numerics": {"method": "sph"}, "object": {"cells": 11, "center": [0.57741, 0.21956],
                "radius": 0.13117, "shape": "circle"}, "tank": {"height": 1.12228, "width": 0.90633}}),
        palm(5.0),
        palm(8.0),
    ];
    for s in captured {
        let r = sim::simulate_json(&s.to_string()).expect("runs to the end");
        let d = &r.diagnostics;
        assert!(r.all_finite(), "{s}");
        assert!(d.instability.is_none(), "{d:?} for {s}");
        assert!(d.max_density_deviation <= 0.03, "{d:?} for {s}");
        assert!(d.max_mach <= 0.2, "{d:?} for {s}");
        assert!(d.stable, "{d:?} for {s}");
    }
}

/// A plain tank with every field valid runs (the generator above does reach valid scenes).
#[test]
fn a_valid_random_scene_runs() {
    let s = json!({"tank": {"width": 0.5, "height": 0.4}, "fluid": {"spacing": 0.02},
        "object": {"shape": "circle", "radius": 0.05, "center": [0.25, 0.2]}, "duration_s": 0.01});
    let r = sim::simulate_json(&s.to_string()).expect("runs");
    assert!(r.all_finite());
}

/// The generator covers both sides: of 64 random scenes, some run and some are refused.
#[test]
fn random_scenes_cover_both_runs_and_refusals() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, TestRng, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::deterministic_rng(Config::default().rng_algorithm),
    );
    let (mut ran, mut refused) = (0, 0);
    for _ in 0..64 {
        let s = scene().new_tree(&mut runner).expect("tree").current();
        match sim::simulate_json(&s.to_string()) {
            // Only a finite, stable result counts as a run; a run stopped as unstable is
            // neither.
            Ok(r) if r.all_finite() && r.diagnostics.stable => ran += 1,
            Ok(_) | Err(SimError::Unstable(_)) => {}
            Err(SimError::Scene(_)) => refused += 1,
            Err(e @ SimError::Stopped { .. }) => panic!("nothing stops this run: {e}"),
        }
    }
    eprintln!("ran {ran}, refused {refused}");
    assert!(ran >= 4 && refused >= 4, "ran {ran}, refused {refused}");
}
