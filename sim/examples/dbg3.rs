fn main() {
    for h in [0.01, 0.005, 0.0025] {
        let json = format!(
            r#"{{"hand": null, "duration_s": 0.1, "fluid": {{"spacing": {h}, "body_force": [0.0, 1.0]}},
          "object": {{"shape": "circle", "radius": 0.1, "center": [0.5, 0.5], "motion": "free", "density": 100.0}},
          "numerics": {{"method": "grid", "cfl": 0.5}}}}"#
        );
        let r = sim::simulate_json(&json).unwrap();
        println!(
            "h {h}: v {:?} steps {} F {:?} wall {:.2}",
            r.velocity.unwrap().linear,
            r.steps,
            r.force,
            r.wall_time_s
        );
    }
}
