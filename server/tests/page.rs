//! The web page in a real browser: Debian's headless Chromium, driven through ChromeDriver's
//! WebDriver protocol (JSON over HTTP, spoken with the loopback client), loads `GET /` from a
//! running service, fills the README's example query, submits it and finds the proven answer,
//! every candidate and the proof's moment plot; a bad palm position shows its error beside the
//! field; the simulate view runs the example and shows its plots and picture; the console
//! stays free of errors. A screenshot of each view is written to `target/page-screenshots/` for
//! a person to look at. `.ci/run` installs `chromium` and `chromium-driver` when missing.

#[path = "../src/cli/loopback.rs"]
mod loopback;

use base64::prelude::{Engine, BASE64_STANDARD};
use serde_json::{json, Value};
use server::service::{self, AppState, Config};
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// A ChromeDriver process, killed when dropped.
struct Driver {
    child: Child,
    addr: SocketAddr,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

fn start_driver() -> Driver {
    assert!(
        Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists(),
        "the browser test needs Debian's chromium and chromium-driver ({CHROMIUM}, {CHROMEDRIVER}); .ci/run installs them"
    );
    let port = free_port();
    let child = Command::new(CHROMEDRIVER)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromedriver starts");
    let addr: SocketAddr = format!("127.0.0.1:{port}").parse().expect("addr");
    let t0 = Instant::now();
    while loopback::request(addr, "GET", "/status", None, &[], Duration::from_secs(2)).is_err() {
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "chromedriver never answered"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    Driver { child, addr }
}

/// One browser session and the few WebDriver commands the test needs.
struct Browser<'a> {
    driver: &'a Driver,
    session: String,
}

impl Browser<'_> {
    fn call(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let body = body.map(|b| b.to_string());
        let a = loopback::request(
            self.driver.addr,
            method,
            path,
            body.as_deref(),
            &[],
            Duration::from_secs(60),
        )
        .expect("chromedriver answers");
        let v = a.json();
        assert!(a.status == 200, "{method} {path}: {} {}", a.status, a.body);
        v["value"].clone()
    }

    fn open(driver: &Driver) -> Browser<'_> {
        let caps = json!({ "capabilities": { "alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": { "binary": CHROMIUM, "args": [
                "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1400,1800"] } } } });
        let a = loopback::request(
            driver.addr,
            "POST",
            "/session",
            Some(&caps.to_string()),
            &[],
            Duration::from_secs(60),
        )
        .expect("a session");
        let v = a.json();
        let session = v["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {}", a.body))
            .to_string();
        Browser { driver, session }
    }

    fn go(&self, url: &str) {
        self.call(
            "POST",
            &format!("/session/{}/url", self.session),
            Some(json!({ "url": url })),
        );
    }

    fn script(&self, js: &str) -> Value {
        self.call(
            "POST",
            &format!("/session/{}/execute/sync", self.session),
            Some(json!({ "script": js, "args": [] })),
        )
    }

    fn element(&self, css: &str) -> String {
        let v = self.call(
            "POST",
            &format!("/session/{}/element", self.session),
            Some(json!({ "using": "css selector", "value": css })),
        );
        v.as_object()
            .and_then(|o| o.values().next())
            .and_then(Value::as_str)
            .unwrap_or_else(|| panic!("no element {css}: {v}"))
            .to_string()
    }

    /// Replaces an input's text the way a person types it.
    fn type_into(&self, css: &str, text: &str) {
        let e = self.element(css);
        self.call(
            "POST",
            &format!("/session/{}/element/{e}/clear", self.session),
            Some(json!({})),
        );
        self.call(
            "POST",
            &format!("/session/{}/element/{e}/value", self.session),
            Some(json!({ "text": text })),
        );
    }

    fn click(&self, css: &str) {
        let e = self.element(css);
        self.call(
            "POST",
            &format!("/session/{}/element/{e}/click", self.session),
            Some(json!({})),
        );
    }

    /// Waits until `js` returns something truthy, and returns it.
    fn wait_for(&self, what: &str, js: &str, limit: Duration) -> Value {
        let t0 = Instant::now();
        loop {
            let v = self.script(js);
            if !(v.is_null() || v == json!(false) || v == json!("") || v == json!(0)) {
                return v;
            }
            let errors = self.script("return window.__errors || []");
            assert!(
                errors.as_array().is_none_or(|e| e.is_empty()),
                "console errors while waiting for {what}: {errors}"
            );
            assert!(t0.elapsed() < limit, "{what} did not appear in {limit:?}");
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    fn screenshot(&self, name: &str) {
        let v = self.call(
            "GET",
            &format!("/session/{}/screenshot", self.session),
            None,
        );
        let png = BASE64_STANDARD
            .decode(v.as_str().unwrap_or_default())
            .expect("a base64 screenshot");
        assert!(png.starts_with(b"\x89PNG"), "not a PNG");
        let dir = repo().join("target/page-screenshots");
        std::fs::create_dir_all(&dir).expect("screenshot dir");
        std::fs::write(dir.join(format!("{name}.png")), png).expect("screenshot written");
    }
}

impl Drop for Browser<'_> {
    fn drop(&mut self) {
        let _ = loopback::request(
            self.driver.addr,
            "DELETE",
            &format!("/session/{}", self.session),
            None,
            &[],
            Duration::from_secs(10),
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn the_page_asks_proves_and_shows_errors_beside_their_field() {
    let t = tempfile::tempdir().expect("tmp");
    let app = service::router(AppState::open(Config::new(t.path().to_path_buf())).expect("opens"));
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("binds");
    let addr = listener.local_addr().expect("addr");
    tokio::spawn(async move { axum::serve(listener, app).await });
    tokio::task::spawn_blocking(move || {
        let driver = start_driver();
        let b = Browser::open(&driver);
        b.go(&format!("http://{addr}/"));
        // The scene is drawn from the simulator's geometry: the object and five hand bars.
        b.wait_for(
            "the scene drawing",
            "return document.querySelectorAll('#scene polygon.hand').length === 5 && document.querySelector('#scene polygon.object')",
            Duration::from_secs(30),
        );
        // The README's query: a -0.1 N m/m moment on the square, palm at (0.5, 0.7) pointing down.
        b.type_into("[id='desired.moment_z']", "-0.1");
        b.type_into("[id='palm.position[0]']", "0.5");
        b.type_into("[id='palm.position[1]']", "0.7");
        b.type_into("[id='palm.approach_deg']", "-90");
        b.script("document.getElementById('preset').value = 'fast'; return true");
        b.click("#ask");
        let moment = b.wait_for(
            "the proven answer",
            "const e = document.getElementById('answer-moment'); return e && !document.getElementById('answer').hidden && e.textContent",
            Duration::from_secs(300),
        );
        let moment: f64 = moment
            .as_str()
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("the answer's moment is a number: {moment}"));
        assert!(moment.is_finite());
        let candidates = b.script("return document.querySelectorAll('#candidates tr').length");
        assert!(candidates.as_u64() >= Some(2), "a header and candidates: {candidates}");
        b.wait_for(
            "the proof's moment plot",
            "return document.querySelector('#proof-plot path.curve')",
            Duration::from_secs(120),
        );
        // Tick labels on a range of moments never read as a row of zeros.
        let ticks = b.script(
            "return [...document.querySelectorAll('#proof-plot text.ytick')].map(t => t.textContent)",
        );
        let ticks: Vec<String> = serde_json::from_value(ticks).expect("ticks");
        b.screenshot("answer");
        let mut unique = ticks.clone();
        unique.sort();
        unique.dedup();
        assert!(unique.len() == ticks.len() && ticks.len() >= 3, "{ticks:?}");
        b.screenshot("answer");
        // A palm outside the tank: the service's problem appears beside the palm's x.
        b.type_into("[id='palm.position[0]']", "7.0");
        b.click("#ask");
        let err = b.wait_for(
            "the error beside palm x",
            "return document.querySelector(\".error[data-for='palm.position[0]']\").textContent",
            Duration::from_secs(60),
        );
        assert!(
            err.as_str().is_some_and(|e| e.contains("palm.position[0]") && e.contains("outside the tank")),
            "{err}"
        );
        b.screenshot("error");
        // A 3D question (since 0.4.11): the cube and the five-finger hand drawn face by face
        // from the simulator's geometry, the view turned, the answer proven at 1 cm. Since
        // 0.4.13 only the faces toward the eye are drawn (three of the cube's; one to three of
        // each of the hand's eleven bars), each cut into tiles painted far to near.
        b.script("const m = document.getElementById('map'); m.value = 'preshape3d'; m.dispatchEvent(new Event('input')); return true");
        b.wait_for(
            "the 3D scene drawing",
            "const faces = (c) => new Set([...document.querySelectorAll(`#scene polygon.${c}`)].map((p) => p.dataset.face)).size; return faces('object') === 3 && faces('hand') >= 11 && faces('hand') <= 33 && document.querySelectorAll('#scene polygon.object').length > 3",
            Duration::from_secs(30),
        );
        let before = b.script("return document.querySelector('#scene polygon.object').getAttribute('points')");
        b.script("const y = document.getElementById('view-yaw'); y.value = '-60'; y.dispatchEvent(new Event('input')); return true");
        let after = b.script("return document.querySelector('#scene polygon.object').getAttribute('points')");
        assert_ne!(before, after, "turning the view redraws the scene");
        b.script("document.getElementById('d3.proof_spacing').value = '0.01'; return true");
        b.click("#ask");
        let moment = b.wait_for(
            "the proven 3D answer",
            "const e = document.getElementById('answer-moment'); return e && !document.getElementById('answer').hidden && e.textContent.includes(',') && e.textContent",
            Duration::from_secs(300),
        );
        let parts: Vec<f64> = moment
            .as_str()
            .map(|s| s.split(',').filter_map(|p| p.trim().parse().ok()).collect())
            .unwrap_or_default();
        assert_eq!(parts.len(), 3, "a moment vector: {moment}");
        let proofs = b.script("return document.querySelectorAll('#candidates tr').length");
        assert!(proofs.as_u64() >= Some(2), "a header and the simulations: {proofs}");
        b.screenshot("answer3d");
        // The 3D approach question (since 0.4.12): the cube drawn alone (the answer places the
        // hand), a held-out sample of the approach dataset asked (index 751, rounded), the
        // answer's palm, aperture and joints shown with its proof.
        b.script("const m = document.getElementById('map'); m.value = 'approach3d'; m.dispatchEvent(new Event('input')); return true");
        b.wait_for(
            "the cube alone",
            "const faces = (c) => new Set([...document.querySelectorAll(`#scene polygon.${c}`)].map((p) => p.dataset.face)).size; return faces('hand') === 0 && faces('object') === 3 && !document.getElementById('d3-bend-field').hidden && document.getElementById('d3-palm-fields').hidden",
            Duration::from_secs(30),
        );
        b.script(
            "const set = (id, v) => { document.getElementById(id).value = String(v); };
             [-0.65, 0.19, -1.7].forEach((v, k) => set(`d3.moment[${k}]`, v));
             set('d3.edge', 0.213);
             [-2.05, -18.77, -0.56].forEach((v, k) => set(`d3.turn[${k}]`, v));
             set('d3.distal_bend', 35); set('d3.proof_spacing', '0.01'); return true",
        );
        b.click("#ask");
        let aperture = b.wait_for(
            "the proven 3D approach",
            "const e = document.getElementById('answer-aperture'); return e && !document.getElementById('answer').hidden && e.textContent",
            Duration::from_secs(300),
        );
        let aperture: f64 = aperture.as_str().and_then(|s| s.parse().ok()).unwrap_or(0.0);
        assert!((0.1..0.6).contains(&aperture), "an aperture in metres: {aperture}");
        b.wait_for(
            "the approach's hand drawn",
            "const faces = (c) => new Set([...document.querySelectorAll(`#scene polygon.${c}`)].map((p) => p.dataset.face)).size; return faces('hand') >= 11 && faces('hand') <= 33",
            Duration::from_secs(30),
        );
        b.screenshot("approach3d");
        // The simulate view: the built-in example, its plots and the picture at the end.
        b.click("button[data-view='simulate']");
        b.click("#run-scene");
        b.wait_for(
            "the simulated result",
            "return !document.getElementById('sim-result').hidden && document.querySelectorAll('#cell-plot rect.bar').length >= 16 && document.getElementById('sim-picture').naturalWidth > 0",
            Duration::from_secs(120),
        );
        b.screenshot("simulate");
        // A 3D scene pasted in (since 0.4.16 shown as a 3D result): the asymmetric two-finger pinch
        // over a free cube, its moment vector over time, the face cells, and how far the cube moved.
        let scene3d = std::fs::read_to_string(repo().join("tests/scenes/good/two_finger_3d.json"))
            .expect("the 3D test scene");
        let mut scene3d: serde_json::Value = serde_json::from_str(&scene3d).expect("JSON");
        scene3d["object"]["motion"] = json!("free");
        scene3d["hand"]["fingers"][1]["joint_speeds_rad_s"] = json!([0.2, 0.0]);
        b.script(&format!(
            "document.getElementById('scene-json').value = {}; return true",
            serde_json::to_string(&scene3d.to_string()).expect("a JS string")
        ));
        b.click("#run-scene");
        b.wait_for(
            "the simulated 3D result",
            "const e = document.getElementById('sim-free-moved'); return e && !document.getElementById('sim-result').hidden && document.querySelectorAll('#cell-plot rect.bar').length === 96 && e.textContent",
            Duration::from_secs(120),
        );
        b.screenshot("simulate3d");
        // Jobs and models: the registry lists the committed models, one active per map.
        b.click("button[data-view='jobs']");
        b.wait_for(
            "the model list",
            "return [...document.querySelectorAll('#models td')].filter(t => t.textContent === 'active').length === 2",
            Duration::from_secs(30),
        );
        b.screenshot("jobs");
        let errors = b.script("return window.__errors");
        assert_eq!(errors, json!([]), "console errors: {errors}");
    })
    .await
    .expect("the browser test ran");
}
