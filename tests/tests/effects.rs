//! The optional effects (sim::effects): each runs only when a scene asks for it, and each is
//! checked against a reference with its source named: hydrostatics, Archimedes, the dam break
//! of Martin & Moyce (1952), the viscous decay of a shear mode between no-slip walls, rigid-body
//! rest and turning, and the compliance trends of thesis section 4.3.8.

mod common;

use common::{example, run};
use sim::scene::{parse, Scene};
use sim::units::{Real, Vec2};
use sim::{SimResult, Simulation};

const G: Real = 9.81;
const RHO: Real = 1000.0;

const OPTIONAL: [&str; 6] = [
    "gravity",
    "free_surface",
    "laminar_viscosity",
    "rigid_body",
    "object_springs",
    "finger_springs",
];

fn scene(json: &str) -> Scene {
    parse(json).unwrap_or_else(|e| panic!("{json}: {e}"))
}

/// Which optional effects a result ran, by its `effects` list, checked against its timings.
fn optional_effects(r: &SimResult) -> Vec<&'static str> {
    let listed: Vec<&'static str> = OPTIONAL
        .into_iter()
        .filter(|e| r.effects.iter().any(|x| x == e))
        .collect();
    let timed: Vec<&'static str> = OPTIONAL
        .into_iter()
        .filter(|e| r.timings.contains_key(*e))
        .collect();
    assert_eq!(listed, timed, "effects and timings disagree");
    listed
}

/// SPEC section 4: a fully immersed, fixed-object scene pays for none of the optional effects,
/// and each effect scene runs exactly the effects it asks for, each with its own timing.
#[test]
fn only_the_effects_a_scene_asks_for_run() {
    let plain = run(example(|s| s.duration_s = 0.05));
    assert!(optional_effects(&plain).is_empty(), "{:?}", plain.effects);
    let cases: [(&str, Box<dyn Fn(&mut sim::scene::SceneSpec)>, Vec<&str>); 5] = [
        (
            "free surface",
            Box::new(|s| s.fluid.fill_height = Some(0.9)),
            vec!["gravity", "free_surface"],
        ),
        (
            "viscous",
            Box::new(|s| s.fluid.viscosity = 1e-6),
            vec!["laminar_viscosity"],
        ),
        (
            "free object",
            Box::new(|s| s.object.as_mut().unwrap().motion = sim::scene::Motion::Free),
            vec!["rigid_body"],
        ),
        (
            "soft object",
            Box::new(|s| s.object.as_mut().unwrap().compliance = Some(spring(1e4, 1.0))),
            vec!["object_springs"],
        ),
        (
            "flexible fingers",
            Box::new(|s| s.hand.as_mut().unwrap().compliance = Some(spring(1e3, 1.0))),
            vec!["finger_springs"],
        ),
    ];
    for (name, change, expected) in cases {
        let r = run(example(|s| {
            s.duration_s = 0.05;
            change(s);
        }));
        assert_eq!(optional_effects(&r), expected, "{name}");
        assert!(r.all_finite(), "{name}");
    }
}

fn spring(stiffness: Real, damping: Real) -> sim::scene::spec::ComplianceSpec {
    sim::scene::spec::ComplianceSpec { stiffness, damping }
}

/// Hydrostatics (Pascal): in a still tank with a free surface the pressure is `rho g d` at
/// depth `d`, and the water stays at rest. After 0.3 s (about 60 acoustic crossings of the
/// depth), below the surface layer, every particle's pressure is within 1.5% of `rho g H` of
/// the hydrostatic value, and no particle moves faster than 1% of `sqrt(g H)`.
/// (The same check as the hydrostatic tank of Adami, Hu & Adams 2012, section 4.1.)
#[test]
fn still_water_with_a_free_surface_is_hydrostatic() {
    let depth = 0.4;
    let s = scene(&format!(
        r#"{{"tank": {{"width": 0.4, "height": 0.5}},
            "fluid": {{"spacing": 0.01, "fill_height": {depth}}}, "duration_s": 0.3}}"#
    ));
    let mut sim = Simulation::new(s).expect("builds");
    let r = sim.run(|_| {}).expect("runs");
    let scale = RHO * G * depth;
    let f = sim.fluid();
    let mut worst: Real = 0.0;
    for (x, p) in f.pos.iter().zip(&f.pressure) {
        if x.y < depth - 0.04 {
            worst = worst.max((p - RHO * G * (depth - x.y)).abs() / scale);
        }
    }
    assert!(worst < 0.015, "pressure off hydrostatic by {worst:.4} of rho g H");
    let speed = r.diagnostics.max_speed / (G * depth).sqrt();
    assert!(speed < 0.01, "still water moved at {speed:.4} sqrt(g H)");
    assert!(r.diagnostics.stable);
}

/// Archimedes: a fixed object under the surface takes an upward force equal to the weight of
/// the water it displaces, `rho g A`, within 2%, and no moment when it is symmetric (within
/// 1e-3 of the force times its size), for a square and a circle.
#[test]
fn buoyancy_equals_the_displaced_weight_with_no_moment() {
    for (object, area) in [
        (
            r#"{"shape": "rectangle", "width": 0.1, "height": 0.1, "center": [0.2, 0.2]}"#,
            0.01,
        ),
        (
            r#"{"shape": "circle", "radius": 0.06, "center": [0.2, 0.2]}"#,
            std::f64::consts::PI * 0.06 * 0.06,
        ),
    ] {
        let r = run(scene(&format!(
            r#"{{"tank": {{"width": 0.4, "height": 0.5}},
                "fluid": {{"spacing": 0.01, "fill_height": 0.4}},
                "object": {object}, "duration_s": 0.3}}"#
        )));
        let weight = RHO * G * area;
        let lift = r.force[1] / weight - 1.0;
        assert!(lift.abs() < 0.02, "{object}: buoyancy off by {lift:.4}");
        assert!(r.force[0].abs() < 0.02 * weight, "{object}: side force {}", r.force[0]);
        let size = area.sqrt();
        assert!(
            r.moment_z.abs() < 1e-3 * weight * size,
            "{object}: moment {}",
            r.moment_z
        );
    }
}

/// The collapse of a water column of width `a` and height `2a` (Martin & Moyce 1952, Phil.
/// Trans. R. Soc. A 244, 312-324, figure for n^2 = 2): the surge front `Z = x / a` against
/// `T = t sqrt(2 g / a)`. Their measured points (as digitised in the TrixiParticles.jl
/// validation data) from T = 0.8 to 1.9 are matched within 10%, the usual SPH agreement for
/// this case (the experiment's gate lifts in finite time, which delays its early front).
#[test]
fn dam_break_surge_front_follows_martin_and_moyce() {
    let a = 0.1;
    let s = scene(&format!(
        r#"{{"tank": {{"width": 0.5, "height": 0.3}},
            "fluid": {{"spacing": 0.004, "region": [0.0, 0.0, {a}, {}]}},
            "duration_s": {}}}"#,
        2.0 * a,
        2.0 / (2.0 * G / a).sqrt()
    ));
    let mut sim = Simulation::new(s).expect("builds");
    let scale = (2.0 * G / a).sqrt();
    let mut front: Vec<(Real, Real)> = Vec::new();
    while sim.end_reason().is_none() {
        sim.step().expect("stable");
        let x = sim
            .fluid()
            .pos
            .iter()
            .filter(|p| p.y < 0.05 * a)
            .fold(0.0 as Real, |m, p| m.max(p.x));
        front.push((sim.time() * scale, x / a));
    }
    let measured = [
        (0.79556, 1.43732),
        (0.97016, 1.67128),
        (1.13698, 1.89286),
        (1.29153, 2.10882),
        (1.44156, 2.33378),
        (1.62065, 2.56436),
        (1.75728, 2.78708),
        (1.92861, 3.00078),
    ];
    for (t, z) in measured {
        let k = front.partition_point(|(ft, _)| *ft < t);
        let sim_z = front[k.min(front.len() - 1)].1;
        let err = sim_z / z - 1.0;
        assert!(err.abs() < 0.10, "T = {t}: Z = {sim_z:.3} vs {z} ({err:+.3})");
    }
}

/// Laminar viscosity (Morris, Fox & Zhu 1997): the shear mode `u = U sin(2 pi y / H)` between
/// no-slip walls `y = 0, H` is an exact solution of the Stokes equations decaying as
/// `exp(-nu k^2 t)`, `k = 2 pi / H` (one term of the series solution of transient Couette and
/// Poiseuille flow). Its zero net flux lets it run in a closed tank: away from the end walls
/// the flow is the plane one. With artificial viscosity off, the amplitude after one e-folding
/// time matches the analytic decay within 3%, and without laminar viscosity it barely decays.
#[test]
fn a_shear_mode_decays_at_the_viscous_rate() {
    let (h, nu, u0) = (0.1, 1e-3, 0.01);
    let k = 2.0 * std::f64::consts::PI / h;
    let t_end = 1.0 / (nu * k * k);
    let amplitude = |sim: &Simulation| {
        let f = sim.fluid();
        let (mut num, mut den) = (0.0, 0.0);
        for (x, v) in f.pos.iter().zip(&f.vel) {
            if (x.x - 0.2).abs() < 0.05 {
                let s = (k * x.y).sin();
                num += v.x * s;
                den += s * s;
            }
        }
        num / den
    };
    let mut decay = Vec::new();
    for viscosity in [nu, 0.0] {
        let s = scene(&format!(
            r#"{{"tank": {{"width": 0.4, "height": {h}}},
                "fluid": {{"spacing": 0.004, "viscosity": {viscosity}}},
                "numerics": {{"artificial_viscosity": 0.0}}, "duration_s": {t_end}}}"#
        ));
        let mut sim = Simulation::new(s).expect("builds");
        sim.set_fluid_velocity(|x| Vec2::new(u0 * (k * x.y).sin(), 0.0));
        let a0 = amplitude(&sim);
        sim.run(|_| {}).expect("runs");
        decay.push(amplitude(&sim) / a0);
    }
    let expected = (-1.0 as Real).exp();
    let err = decay[0] / expected - 1.0;
    assert!(err.abs() < 0.03, "decay {:.4} vs {expected:.4} ({err:+.4})", decay[0]);
    assert!(decay[1] > 0.9, "inviscid run decayed to {:.4}", decay[1]);
}

/// A free object as dense as the water, at rest in still water under a free surface, stays at
/// rest (buoyancy balances its weight through the pressure on its particles): after 0.3 s it has
/// moved less than a tenth of a particle spacing and turned less than 0.1 degree. A denser one
/// sinks and a lighter one rises.
#[test]
fn a_neutrally_buoyant_free_object_stays_at_rest() {
    let run_with = |density: Real| {
        run(scene(&format!(
            r#"{{"tank": {{"width": 0.4, "height": 0.5}},
                "fluid": {{"spacing": 0.01, "fill_height": 0.4}},
                "object": {{"shape": "rectangle", "width": 0.1, "height": 0.1,
                            "center": [0.2, 0.2], "motion": "free", "density": {density}}},
                "duration_s": 0.3}}"#
        )))
    };
    let r = run_with(RHO);
    let pose = r.pose.as_ref().expect("a free object reports its pose");
    let moved = (Vec2::from(pose.center) - Vec2::new(0.2, 0.2)).length();
    assert!(moved < 0.1 * 0.01, "moved {moved:.2e} m");
    assert!(pose.angle_deg.abs() < 0.1, "turned {} deg", pose.angle_deg);
    assert!(!r.series.angle_deg.is_empty() && r.series.angle_deg.len() == r.series.pose_t.len());
    let heavy = run_with(1.5 * RHO);
    let light = run_with(0.7 * RHO);
    let vy = |r: &SimResult| r.velocity.as_ref().expect("velocity").linear[1];
    assert!(vy(&heavy) < 0.0, "denser object did not sink: {}", vy(&heavy));
    assert!(vy(&light) > 0.0, "lighter object did not rise: {}", vy(&light));
}

/// The tilted pinch turns a fixed object clockwise (its angular impulse is negative); released
/// (`motion: "free"`) the same object does turn clockwise, by the end of the approach.
#[test]
fn a_free_object_turns_the_way_the_fixed_moment_says() {
    let tilted = |free: bool| {
        example(|s| {
            s.hand.as_mut().unwrap().palm.position = [0.58, 0.75];
            s.hand.as_mut().unwrap().palm.approach_deg = -105.0;
            if free {
                s.object.as_mut().unwrap().motion = sim::scene::Motion::Free;
            }
        })
    };
    let fixed = run(tilted(false));
    assert_eq!(fixed.tendency.rotation, sim::result::Rotation::Clockwise);
    let free = run(tilted(true));
    let pose = free.pose.as_ref().expect("pose");
    let spin = free.velocity.as_ref().expect("velocity").angular_rad_s;
    assert!(pose.angle_deg < 0.0, "free object turned {} deg", pose.angle_deg);
    assert!(spin < 0.0, "free object spins at {spin} rad/s");
    assert!(free.diagnostics.stable);
}

fn soft_object(speed: Real, stiffness: Real) -> SimResult {
    run(example(|s| {
        let h = s.hand.as_mut().unwrap();
        h.joint_speeds_rad_s = [-speed, 0.0, speed, 0.0];
        s.object.as_mut().unwrap().compliance = Some(spring(stiffness, 0.05 * stiffness.sqrt()));
    }))
}

fn flexible_fingers(speed: Real, stiffness: Real) -> SimResult {
    run(example(|s| {
        let h = s.hand.as_mut().unwrap();
        h.joint_speeds_rad_s = [-speed, 0.0, speed, 0.0];
        h.compliance = Some(spring(stiffness, 0.05 * stiffness.sqrt()));
    }))
}

/// Thesis section 4.3.8: "the deformation of the object is seen to increase with respect to
/// increasing angular velocities of the fingers"; and a stiffer surface deforms less. Both for
/// the object's surface springs and for the flexible fingertips.
#[test]
fn deformation_grows_with_finger_speed_and_shrinks_with_stiffness() {
    for (what, f) in [
        ("object", soft_object as fn(Real, Real) -> SimResult),
        ("fingers", flexible_fingers),
    ] {
        let d = |r: SimResult| {
            assert!(r.all_finite() && r.diagnostics.stable, "{what}");
            r.deformation.expect("compliance reports its deformation").max_m
        };
        let base = d(f(0.4, 2e3));
        let faster = d(f(0.8, 2e3));
        let stiffer = d(f(0.4, 2e4));
        assert!(base > 0.0, "{what}: no deformation");
        assert!(faster > 1.2 * base, "{what}: {faster:.3e} vs {base:.3e} at twice the speed");
        assert!(stiffer < 0.5 * base, "{what}: {stiffer:.3e} vs {base:.3e} ten times stiffer");
    }
}
