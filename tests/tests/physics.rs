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

/// The moment settles as the spacing shrinks: the mean moment over the first 0.15 s of the
/// unequal-speed pinch keeps its sign at spacings 0.014, 0.01 and 0.007, and each spacing moves
/// it by under a quarter. Measured since 0.4.2: -0.088, -0.094, -0.109 N m/m (7% and 15%).
/// Until 0.4.1 this test asked instead that the second change be smaller than the first, and
/// passed on -0.067, -0.114, -0.127 (70% and 11%): the coarse run's early window then held the
/// fluid falling into the gap the lattice fill left beside the solids, which the packed start
/// removed. SPH does not converge monotonically on the immersed pinches at these spacings (the
/// studies against the converged grid, `docs/accuracy/both*`, scatter by 3-52%), so what is
/// checked is that the scatter stays bounded. (The grid gives -0.054 and -0.058 N m/m over this
/// window at 5 and 2.5 mm: SPH is 60-90% above it.)
#[test]
fn moment_settles_with_resolution() {
    let m: Vec<f64> = [0.014, 0.01, 0.007]
        .iter()
        .map(|dx| mean_moment(&run(unequal_speeds(*dx, 0.4, 0.15))))
        .collect();
    println!("mean moment over 0.15 s at 0.014, 0.01, 0.007: {m:?}");
    assert!(m.iter().all(|x| *x < 0.0), "{m:?}");
    for pair in m.windows(2) {
        let change = (pair[1] - pair[0]).abs() / pair[0].abs();
        assert!(
            change < 0.25,
            "a spacing moved the moment by {change:.3}: {m:?}"
        );
    }
}

/// A circle takes a smaller moment than the square under the same hand (thesis section 4.3.6):
/// the pressure on a circle pushes along its radius, through its centre, so its pressure moment
/// vanishes (to rounding) while the square's is clearly clockwise. The closing fingers push the
/// water down onto the circle over the run: its mean vertical force is negative (measured
/// -32 N/m here; the grid gives -14.7 N/m at 5 mm). The end window's force is not the measure:
/// SPH's swings by +-50 N/m from spacing to spacing there (the grid's is -3.0 N/m), and until
/// 0.4.2 its -88 N/m at this spacing, the fluid still falling into the gap the lattice fill left
/// around the circle, passed this check.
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
    let s = &circle.series;
    let end = *s.t.last().expect("samples");
    let mean_down = sim::measure::interval_average(&s.t, &s.force_y, 0.0, end);
    println!(
        "circle: mean vertical force {mean_down:.3} N/m, end window {:.3}",
        circle.force[1]
    );
    assert!(
        mean_down < 0.0,
        "the water pushed up on the circle: {mean_down} N/m"
    );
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

/// Mean kernel sum of the fluid within 1.5 spacings of the object, right after the build, and
/// the smallest distance from any fluid particle to the object (in spacings).
fn fill_beside_the_object(shifting: bool) -> (f64, f64) {
    let scene = example(|s| {
        s.hand = None;
        s.numerics.particle_shifting = shifting;
        let o = s.object.as_mut().expect("object");
        o.center = [0.5037, 0.4113];
        o.angle_deg = 17.0;
    });
    let dx = scene.spacing;
    let mut sim = Simulation::new(scene).expect("builds");
    sim.evaluate_rates();
    let object = sim.scene().object.clone().expect("object");
    let f = sim.fluid();
    let (mut sum, mut n, mut closest) = (0.0, 0, f64::INFINITY);
    for (x, k) in f.pos.iter().zip(&f.kernel_sum) {
        let d = object.sdf(*x) / dx;
        closest = closest.min(d);
        if d < 1.5 {
            sum += k;
            n += 1;
        }
    }
    (sum / n as f64, closest)
}

/// The lattice fill leaves a gap beside a solid that is not on the lattice: the first fluid
/// row stands 0.45 to 1.45 spacings from a tilted square's outline, and the kernel sums there
/// fall short of 1. The packing before the first step (`physics::shifting`, on with particle
/// shifting) closes it without pushing any particle into the solid. Measured at the
/// `fast` spacing: 0.876 plain, 0.966 packed; bounds 0.9 and 0.95. No particle comes within 0.3 spacings of the
/// outline (measured 0.43; the solid's own particles keep the fluid off).
#[test]
fn the_packed_fill_closes_the_gap_beside_an_off_lattice_solid() {
    let (plain, _) = fill_beside_the_object(false);
    let (packed, closest) = fill_beside_the_object(true);
    eprintln!("mean kernel sum beside the square: plain {plain:.3}, packed {packed:.3}; closest {closest:.2} dx");
    assert!(
        plain < 0.9,
        "the plain lattice fill leaves no gap to close: {plain}"
    );
    assert!(packed > 0.95, "packing left the gap: {packed}");
    assert!(
        closest > 0.3,
        "packing pushed fluid into the solid: {closest} spacings"
    );
}

/// The packing moves nothing within a kernel's support of a free surface, so the water's
/// outline stays where the scene put it: the particles there are the plain lattice's, exactly.
#[test]
fn the_packing_leaves_the_free_surface_where_the_scene_put_it() {
    let near_surface = |shifting: bool| {
        let scene = example(|s| {
            s.hand = None;
            s.fluid.fill_height = Some(0.7);
            s.numerics.particle_shifting = shifting;
        });
        let sim = Simulation::new(scene).expect("builds");
        let support = sim.params().kernel.support();
        let water = sim.scene().water;
        let mut at: Vec<(i64, i64)> = sim
            .fluid()
            .pos
            .iter()
            .filter(|x| water.surface_distance(**x) < support)
            .map(|x| ((x.x * 1e9).round() as i64, (x.y * 1e9).round() as i64))
            .collect();
        at.sort_unstable();
        at
    };
    let (plain, packed) = (near_surface(false), near_surface(true));
    assert!(!plain.is_empty());
    assert_eq!(plain, packed);
}
