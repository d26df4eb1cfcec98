//! The generated Python client (`clients/python`) against the real binary: the committed copy of
//! the OpenAPI document is the one the service serves, it validates as OpenAPI 3.1, and
//! `clients/python/tests/test_client.py` runs every kind of call through the client.
//! Needs Python 3 with pip: the client and `openapi-spec-validator` are installed with
//! `pip install --target` into this test's own folder under `target/`, again only when the
//! committed document changes, and nothing is installed outside it.

mod common;

use std::path::PathBuf;
use std::process::Command;
use std::sync::Mutex;

/// The folder the client and the validator are installed into, installed once per document.
fn python_packages() -> PathBuf {
    static INSTALL: Mutex<()> = Mutex::new(());
    let _one_at_a_time = INSTALL.lock().unwrap_or_else(|p| p.into_inner());
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("python-client");
    let stamp = dir.join("installed-from-openapi.json");
    let document = std::fs::read(common::repo_file("clients/python/openapi.json"))
        .expect("clients/python/openapi.json");
    if std::fs::read(&stamp).ok().as_ref() != Some(&document) {
        let _ = std::fs::remove_dir_all(&dir);
        let client = common::repo_file("clients/python");
        let out = Command::new("python3")
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
            ])
            .arg("--target")
            .arg(&dir)
            .arg(&client)
            .arg("openapi-spec-validator")
            .output()
            .expect("python3 runs");
        assert!(
            out.status.success(),
            "pip install --target {} clients/python openapi-spec-validator: {}",
            dir.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::write(&stamp, &document).expect("stamp");
    }
    dir
}

fn python(args: &[&str]) -> std::process::Output {
    Command::new("python3")
        .env("PYTHONPATH", python_packages())
        .args(args)
        .output()
        .expect("python3 runs")
}

#[test]
fn the_committed_document_is_the_served_one_and_validates() {
    let committed = common::repo_file("clients/python/openapi.json");
    let text = std::fs::read_to_string(&committed).expect("clients/python/openapi.json");
    let committed_doc: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    assert!(
        committed_doc == server::service::openapi_document(),
        "clients/python/openapi.json is not what the service serves: run clients/python/regenerate.sh"
    );
    let path = committed.to_string_lossy().to_string();
    let out = python(&["-m", "openapi_spec_validator", &path]);
    assert!(
        out.status.success(),
        "openapi-spec-validator: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_python_client_asks_simulates_trains_and_gets_problems() {
    let data = tempfile::tempdir().expect("tmp");
    let token = "client-test-token";
    let service = common::Service::start(data.path(), &["--token", token]);
    let script = common::repo_file("clients/python/tests/test_client.py");
    let script = script.to_string_lossy().to_string();
    let out = python(&[&script, "--url", &service.url, "--token", token]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the client test failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("client test passed"), "{stdout}");
}
