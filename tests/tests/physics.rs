//! Physics tests of the simulator: rest, conservation, the pressure load on a body, symmetry,
//! determinism. Each states its tolerance and why.

mod common;

use common::{circle_object, example, hash_unit, run};
use sim::units::Vec2;
use sim::Simulation;

/// A still tank with a fixed object and a motionless hand stays exactly still: every force of
/// the discretisation cancels at rest (no spurious currents at all, tolerance 0).
#[test]
fn still_water_stays_still() {
    let scene = example(|s| {
        s.hand.as_mut().expect("hand").joint_speeds_rad_s = [0.0; 4];
        s.object = Some(circle_object());
        s.duration_s = 0.2;
    });
    let r = run(scene);
    assert_eq!(r.diagnostics.max_speed, 0.0);
    assert_eq!(r.diagnostics.max_density_deviation, 0.0);
    assert!(r.series.moment_z.iter().all(|m| *m == 0.0));
}

/// Random velocity noise in a closed tank decays: with no energy source, kinetic energy never
/// exceeds its initial value by more than 1% (the acoustic exchange with compression energy),
/// and after 0.3 s is lower than at the start.
#[test]
fn velocity_noise_decays_without_a_source() {
    let scene = example(|s| {
        s.hand = None;
        s.duration_s = 0.3;
        s.numerics.sound_speed = Some(5.0);
    });
    let mut sim = Simulation::new(scene).expect("builds");
    sim.set_fluid_velocity(|x| {
        let k = ((x.x * 1e4) as u64) * 100_003 + (x.y * 1e4) as u64;
        Vec2::new(hash_unit(2 * k), hash_unit(2 * k + 1)) * 1e-2
    });
    let e0 = sim.fluid().kinetic_energy();
    let mut emax: f64 = 0.0;
    while sim.end_reason().is_none() {
        sim.step().expect("stable");
        emax = emax.max(sim.fluid().kinetic_energy());
    }
    let e1 = sim.fluid().kinetic_energy();
    assert!(emax <= 1.01 * e0, "kinetic energy grew: {emax} > {e0}");
    assert!(e1 < e0, "no dissipation: {e1} vs {e0}");
}

/// The neighbour passes evaluate the continuity equation (with its density diffusion) and the
/// momentum equation (pressure and artificial viscosity, fluid and solid neighbours) as their
/// modules write them, over the pairs found once per step: checked on a stirred, compressed
/// tank with the example's object and hand against a direct sum over every pair of particles,
/// written here from the formulas (the passes share each pair's kernel work and take
/// `1 / (r^2 + eta^2)` once, so the tolerance is rounding, 1e-9 of the largest term).
#[test]
fn the_neighbour_passes_evaluate_the_equations_as_written() {
    let scene = example(|_| {});
    let mut sim = Simulation::new(scene).expect("builds");
    sim.set_fluid_velocity(|x| {
        let k = ((x.x * 1e4) as u64) * 100_003 + (x.y * 1e4) as u64;
        Vec2::new(hash_unit(2 * k), hash_unit(2 * k + 1)) * 0.05
    });
    sim.set_fluid_density(|x| 1000.0 * (1.0 + 2e-3 * (31.0 * x.x).sin() * (17.0 * x.y).cos()));
    sim.evaluate_rates();
    let (f, s, prm) = (sim.fluid(), sim.solids(), sim.params());
    let k = prm.kernel;
    let (h, c0, m) = (k.h(), prm.eos.c0, f.mass);
    let eta2 = 0.01 * h * h;
    let (mut worst_rate, mut scale_rate) = (0.0_f64, 0.0_f64);
    let (mut worst_acc, mut scale_acc) = (0.0_f64, 0.0_f64);
    for i in 0..f.len() {
        let (xi, vi, ri, pi) = (f.pos[i], f.vel[i], f.rho[i], f.pressure[i]);
        let (mut div, mut diff, mut acc) = (0.0, 0.0, Vec2::ZERO);
        for j in 0..f.len() {
            let xij = xi - f.pos[j];
            let r = xij.length();
            if j == i || r >= k.support() {
                continue;
            }
            let grad = xij * (k.dw_dr(r) / r);
            let vj = m / f.rho[j];
            div += vj * (vi - f.vel[j]).dot(grad);
            diff += 2.0 * (f.rho[j] - ri) * (-k.dw_dr(r) * r) / (r * r + eta2) * vj;
            let vx = (vi - f.vel[j]).dot(xij);
            let visc = if vx < 0.0 {
                -prm.alpha * c0 * h * vx / (r * r + eta2) / (0.5 * (ri + f.rho[j]))
            } else {
                0.0
            };
            acc -= grad * (m * (pi / (ri * ri) + f.pressure[j] / (f.rho[j] * f.rho[j]) + visc));
        }
        for w in 0..s.len() {
            let xiw = xi - s.pos[w];
            let r = xiw.length();
            if r <= 0.0 || r >= k.support() {
                continue;
            }
            let grad = xiw * (k.dw_dr(r) / r);
            div += s.volume[w] * (vi - s.vel[w]).dot(grad);
            // Adami et al. 2012 without gravity: p_w = p_i - rho_i a_w . (x_w - x_i), rho_w = rho_i.
            let pw = pi - ri * s.acc[w].dot(-xiw);
            let vx = (vi - s.vel[w]).dot(xiw);
            let visc = if vx < 0.0 {
                -prm.alpha * c0 * h * vx / (r * r + eta2) / ri
            } else {
                0.0
            };
            acc -= grad * (ri * s.volume[w] * ((pi + pw) / (ri * ri) + visc));
        }
        let rate = ri * div + prm.delta * h * c0 * diff;
        worst_rate = worst_rate.max((rate - f.drho[i]).abs());
        scale_rate = scale_rate.max(rate.abs());
        worst_acc = worst_acc.max((acc - f.acc[i]).length());
        scale_acc = scale_acc.max(acc.length());
    }
    assert!(
        scale_rate > 0.0 && scale_acc > 0.0,
        "the state is not stirred"
    );
    assert!(
        worst_rate <= 1e-9 * scale_rate,
        "density rate off by {worst_rate} (largest {scale_rate})"
    );
    assert!(
        worst_acc <= 1e-9 * scale_acc,
        "acceleration off by {worst_acc} (largest {scale_acc})"
    );
}

/// Momentum is exchanged, never made: the fluid's total `m a` is exactly the opposite of the
/// sum of the pair forces it puts on every solid particle (walls, object, hand), to rounding
/// (1e-9 of the largest of them), at every step of a driven run.
#[test]
fn fluid_and_solids_exchange_momentum_exactly() {
    let scene = example(|s| s.duration_s = 0.1);
    let mut sim = Simulation::new(scene).expect("builds");
    for _ in 0..40 {
        sim.step().expect("stable");
        let (fluid, solids) = sim.momentum_exchange();
        let scale = fluid.length().max(solids.length()).max(1e-12);
        assert!(
            (fluid + solids).length() <= 1e-9 * scale,
            "t = {}: fluid {fluid} vs solids {solids}",
            sim.time()
        );
    }
}

/// A uniform gauge pressure p pushes every face of the square inwards with p times its length
/// and gives no net force or moment (thesis eq. 4.8). The Shepard-normalised sample of a
/// constant pressure is that constant, so the tolerance is rounding (1e-9).
#[test]
fn uniform_pressure_loads_each_face_with_p_times_its_length() {
    let scene = example(|s| s.hand = None);
    let mut sim = Simulation::new(scene).expect("builds");
    let rho = 1000.0 * (1.0 + 1e-3);
    sim.set_fluid_density(|_| rho);
    let eos = sim.params().eos;
    let p = eos.pressure(rho) - eos.background;
    let loads = sim.current_loads().expect("object");
    let face = |k: usize| {
        loads.cell_forces[4 * k..4 * k + 4]
            .iter()
            .fold(Vec2::ZERO, |a, b| a + *b)
    };
    let inward = [Vec2::X, Vec2::Y, -Vec2::X, -Vec2::Y]; // left, bottom, right, top faces
    for (k, n) in inward.iter().enumerate() {
        let f = face(k);
        let expected = *n * (p * 0.2);
        assert!(
            (f - expected).length() <= 1e-9 * expected.length(),
            "face {k}: {f} vs {expected}"
        );
    }
    assert!(loads.force.length() <= 1e-9 * p);
    assert!(loads.moment.abs() <= 1e-9 * p);
}

fn mirror_cell(c: usize) -> usize {
    match c {
        0..=3 => 11 - c,
        4..=7 => 11 - c,
        8..=11 => 11 - c,
        _ => 27 - c,
    }
}

/// A symmetric pinch over a symmetric square gives no moment (thesis figure 6.7b): the net
/// moment is under 1e-6 of the cells' gross moment and the tendency is `none`.
#[test]
fn symmetric_pinch_gives_no_moment() {
    let r = run(example(|_| {}));
    let gross: f64 = r.cell_moments.iter().map(|m| m.abs()).sum();
    assert!(gross > 0.0);
    assert!(
        r.moment_z.abs() <= 1e-6 * gross,
        "{} vs gross {gross}",
        r.moment_z
    );
    assert_eq!(r.tendency.rotation, sim::result::Rotation::None);
    for c in 0..16 {
        let (a, b) = (r.cell_moments[c], r.cell_moments[mirror_cell(c)]);
        assert!((a + b).abs() <= 1e-6 * gross, "cells {c}: {a} vs {b}");
    }
}

/// Mirroring a scene about the object's vertical axis mirrors the result: the moment and the
/// horizontal force change sign, the cells trade places (tolerance 1e-6 of the gross moment:
/// the discretisation is itself mirror-symmetric, so only rounding separates the two runs).
#[test]
fn mirrored_scene_gives_the_opposite_moment() {
    let tilted = |s: &mut sim::scene::SceneSpec| {
        let h = s.hand.as_mut().expect("hand");
        h.palm.position = [0.53, 0.72];
        h.palm.approach_deg = -95.0;
        h.joint_speeds_rad_s = [-0.4, 0.0, 0.25, 0.0];
    };
    let a = run(example(tilted));
    let b = run(example(|s| {
        tilted(s);
        let h = s.hand.as_mut().expect("hand");
        h.palm.position[0] = 1.0 - h.palm.position[0];
        h.palm.approach_deg = -180.0 - h.palm.approach_deg;
        let (j, w) = (h.joints_deg, h.joint_speeds_rad_s);
        h.joints_deg = [-j[2], -j[3], -j[0], -j[1]];
        h.joint_speeds_rad_s = [-w[2], -w[3], -w[0], -w[1]];
    }));
    let gross: f64 = a.cell_moments.iter().map(|m| m.abs()).sum();
    assert!(
        a.moment_z.abs() > 1e-3 * gross,
        "the tilted scene should turn the object"
    );
    assert!(
        (a.moment_z + b.moment_z).abs() <= 1e-6 * gross,
        "{} vs {}",
        a.moment_z,
        b.moment_z
    );
    assert!((a.force[0] + b.force[0]).abs() <= 1e-6 * gross / 0.1);
    assert!((a.force[1] - b.force[1]).abs() <= 1e-6 * gross / 0.1);
    for c in 0..16 {
        let (x, y) = (a.cell_moments[c], b.cell_moments[mirror_cell(c)]);
        assert!((x + y).abs() <= 1e-6 * gross, "cell {c}: {x} vs {y}");
    }
    let (ta, tb) = (
        a.contact_time_s.expect("contact"),
        b.contact_time_s.expect("contact"),
    );
    assert!((ta - tb).abs() <= 1e-12, "{ta} vs {tb}");
}

/// Serial and parallel runs give the same numbers bit for bit (every stage is a gather in a
/// fixed order).
#[test]
fn serial_and_parallel_runs_agree_bit_for_bit() {
    let go = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| run(example(|s| s.duration_s = 0.08)))
    };
    let (a, b) = (go(1), go(2));
    assert_eq!(a.series, b.series);
    assert_eq!(a.cell_moments, b.cell_moments);
    assert_eq!(a.steps, b.steps);
}

/// Every number of a result is finite and the effects list names what ran, and only that: a
/// full tank with a fixed object and inviscid water runs none of the optional effects the crate
/// names (`sim::effects::NAMES`: gravity, free surface, body force, laminar viscosity, rigid
/// body, object and finger springs).
#[test]
fn result_is_finite_and_lists_its_effects() {
    let r = run(example(|_| {}));
    assert!(r.all_finite());
    assert_eq!(r.end_reason, sim::result::EndReason::Contact);
    assert_eq!(sim::effects::NAMES.len(), 7);
    for absent in sim::effects::NAMES {
        assert!(!r.effects.iter().any(|e| e == absent), "{absent} ran");
    }
    for present in ["pressure", "artificial_viscosity", "hand_kinematics"] {
        assert!(r.effects.iter().any(|e| e == present), "{present} missing");
    }
    assert_eq!(r.cell_moments.len(), 16);
    let sum: f64 = r.cell_moments.iter().sum();
    assert!((sum - r.moment_z).abs() <= 1e-9 * (1.0 + r.moment_z.abs()));
}

/// The unequal-speed pinch (thesis figure 4.9): the right-hand finger closes at `w`, the
/// left-hand one at `w / 2`, and the run lasts `duration` s.
fn unequal_speeds(spacing: f64, w: f64, duration: f64) -> sim::Scene {
    example(|s| {
        s.preset = None;
        s.fluid.spacing = spacing;
        s.duration_s = duration;
        s.hand.as_mut().expect("hand").joint_speeds_rad_s = [-w, 0.0, 0.5 * w, 0.0];
    })
}

fn mean_moment(r: &sim::SimResult) -> f64 {
    let s = &r.series;
    let end = *s.t.last().expect("samples");
    sim::measure::interval_average(&s.t, &s.moment_z, 0.0, end)
}

/// A faster closing gives a larger moment (thesis section 4.4). Over the same joint travel
/// (0.06 rad), closing twice as fast should give about four times the mean moment, since the
/// pressures the fingers make scale with the square of their speed; the test asks for more
/// than twice, with the same (clockwise) sign. Measured at `fast`: 3.7 times.
#[test]
fn faster_closing_gives_a_larger_moment() {
    let fast = run(unequal_speeds(0.02, 0.4, 0.15));
    let slow = run(unequal_speeds(0.02, 0.2, 0.3));
    let (mf, ms) = (mean_moment(&fast), mean_moment(&slow));
    assert!(mf < 0.0 && ms < 0.0, "clockwise expected: {mf}, {ms}");
    assert!(mf.abs() > 2.0 * ms.abs(), "fast {mf} vs slow {ms}");
}

/// The moment converges as the spacing shrinks: the mean moment over the first 0.15 s of the
/// unequal-speed pinch changes less from spacing 0.01 to 0.007 than from 0.014 to 0.01, and
/// keeps its sign. Measured: -0.067, -0.114, -0.127 N m/m. (Over the longer interval of the
/// accuracy study, `docs/accuracy/`, spacing 0.005 moves back by 10%: the method's scatter.)
#[test]
fn moment_converges_with_resolution() {
    let m: Vec<f64> = [0.014, 0.01, 0.007]
        .iter()
        .map(|dx| mean_moment(&run(unequal_speeds(*dx, 0.4, 0.15))))
        .collect();
    assert!(m.iter().all(|x| *x < 0.0), "{m:?}");
    assert!(
        (m[2] - m[1]).abs() < (m[1] - m[0]).abs(),
        "not converging: {m:?}"
    );
}

/// A circle takes a smaller moment than the square under the same hand (thesis section 4.3.6):
/// the pressure on a circle pushes along its radius, through its centre, so its pressure moment
/// vanishes (to rounding) while the square's is clearly clockwise.
#[test]
fn circle_takes_a_smaller_moment_than_the_square() {
    let square = run(unequal_speeds(0.02, 0.4, 0.15));
    let circle = run({
        let mut s = sim::scene::parse_spec(sim::scene::EXAMPLE_SCENE_JSON).expect("parses");
        s.numerics.method = sim::scene::Method::Sph;
        s.fluid.spacing = 0.02;
        s.duration_s = 0.15;
        s.hand.as_mut().expect("hand").joint_speeds_rad_s = [-0.4, 0.0, 0.2, 0.0];
        s.object = Some(circle_object());
        sim::Scene::check(&s).expect("valid")
    });
    let (ms, mc) = (mean_moment(&square), mean_moment(&circle));
    assert!(mc.abs() < 0.01 * ms.abs(), "circle {mc} vs square {ms}");
    assert_eq!(circle.tendency.rotation, sim::result::Rotation::None);
    assert!(circle.force[1] < 0.0, "the water pushed down on the circle");
}

/// The tilted, offset pinch (thesis figures 6.8-6.9) turns the square clockwise, at every
/// spacing tried, and its mirror image counter-clockwise: the rotation tendency comes from the
/// angular impulse, whose sign the acoustic ringing does not flip.
#[test]
fn tilted_pinch_turns_the_object_clockwise_at_every_spacing() {
    let tilted = |dx: f64, mirror: bool| {
        let mut s = sim::scene::parse_spec(include_str!(
            "../../examples/scenes/pinch_offset_tilted.json"
        ))
        .expect("parses");
        s.fluid.spacing = dx;
        if mirror {
            let h = s.hand.as_mut().expect("hand");
            h.palm.position[0] = 1.0 - h.palm.position[0];
            h.palm.approach_deg = -180.0 - h.palm.approach_deg;
        }
        sim::Scene::check(&s).expect("valid")
    };
    use sim::result::Rotation;
    for dx in [0.02, 0.014] {
        let r = run(tilted(dx, false));
        assert_eq!(r.tendency.rotation, Rotation::Clockwise, "spacing {dx}");
        let mean = sim::measure::interval_average(&r.series.t, &r.series.moment_z, 0.0, 0.2);
        assert!(mean < 0.0, "spacing {dx}: mean moment {mean}");
    }
    let m = run(tilted(0.02, true));
    assert_eq!(m.tendency.rotation, Rotation::Counterclockwise);
}

/// Every end reason is spelt one way: the name the service and datasets print is the one the
/// result's JSON carries.
#[test]
fn end_reasons_are_spelt_as_results_spell_them() {
    use sim::result::EndReason;
    for e in [
        EndReason::Contact,
        EndReason::MaxTime,
        EndReason::ObjectAtWall,
        EndReason::FingersMet,
    ] {
        assert_eq!(
            serde_json::to_value(e).expect("serialises"),
            serde_json::Value::String(e.name().into())
        );
    }
}
