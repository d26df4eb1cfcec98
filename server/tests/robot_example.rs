//! `examples/robot/grasp_from_service.py`, run as a robot's code would run it against the real
//! binary serving on a free loopback port: the preshape it prints in radians is the service's
//! proven answer in degrees, under the contract's joint names, with the palm pose as a
//! quaternion about z.

mod common;

use std::process::Command;

#[test]
fn the_robot_example_prints_the_proven_preshape_in_robot_units() {
    let data = tempfile::tempdir().expect("tmp");
    let service = common::Service::start(data.path(), &[]);
    let url = service.url.clone();
    let script = common::repo_file("examples/robot/grasp_from_service.py");
    let run = |map: &str| {
        let out = Command::new("python3")
            .arg(&script)
            .args([
                "--url", &url, "--map", map, "--preset", "fast", "--moment", "-0.05",
            ])
            .output()
            .expect("python3 runs");
        assert!(
            out.status.success(),
            "{map}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).expect("JSON")
    };
    for map in ["preshape", "approach"] {
        let g = run(map);
        let posture = &g["pre_grasp_posture"];
        assert_eq!(
            posture["joint_names"],
            serde_json::json!([
                "left_proximal",
                "left_distal",
                "right_proximal",
                "right_distal"
            ])
        );
        let radians: Vec<f64> = posture["points"][0]["positions"]
            .as_array()
            .expect("positions")
            .iter()
            .map(|v| v.as_f64().expect("number"))
            .collect();
        assert_eq!(radians.len(), 4, "{map}");
        // The service's answer in degrees, beside it: the radians are those joints.
        let degrees = g["preshape"]["joints_deg"].as_array().expect("joints_deg");
        for (r, d) in radians.iter().zip(degrees) {
            assert!(
                (r - d.as_f64().expect("number").to_radians()).abs() < 1e-12,
                "{map}"
            );
        }
        let shown = g["preshape"]["simulated_moment_z"].as_f64().expect("proof");
        assert!(shown.is_finite(), "{map}: {shown}");
        let q = &g["grasp_pose"]["pose"]["orientation"];
        let (z, w) = (q["z"].as_f64().expect("z"), q["w"].as_f64().expect("w"));
        assert!(
            (z * z + w * w - 1.0).abs() < 1e-12,
            "{map}: not a unit quaternion"
        );
        let yaw = 2.0 * z.atan2(w);
        let d = &g["pre_grasp_approach"]["direction"]["vector"];
        assert!(
            (d["x"].as_f64().expect("x") - yaw.cos()).abs() < 1e-12
                && (d["y"].as_f64().expect("y") - yaw.sin()).abs() < 1e-12,
            "{map}: the approach is not along the palm's x axis"
        );
        if map == "preshape" {
            // The query's palm: at (0.5, 0.7), pointing down (-90 degrees).
            assert!((yaw.to_degrees() + 90.0).abs() < 1e-9, "{yaw}");
            assert!(
                radians.iter().all(|r| r.abs() <= std::f64::consts::PI),
                "{radians:?}"
            );
        }
        assert_eq!(g["grasp_pose"]["header"]["frame_id"], "tank");
    }
    drop(service);
}
