//! The real `preshape` binary serving on a free loopback port, for tests that drive it as an
//! outside program would (the robot example, the Python client).

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};

/// A running `preshape serve`, stopped when dropped.
pub struct Service {
    child: Child,
    /// `http://127.0.0.1:PORT`, as the service printed it.
    pub url: String,
}

impl Service {
    /// Starts the binary on `127.0.0.1:0` with its data in `data_dir` and `extra` arguments,
    /// and waits for the line that names its address.
    pub fn start(data_dir: &Path, extra: &[&str]) -> Service {
        let mut child = Command::new(env!("CARGO_BIN_EXE_preshape"))
            .args(["serve", "--addr", "127.0.0.1:0", "--data-dir"])
            .arg(data_dir)
            .args(extra)
            .stderr(Stdio::piped())
            .stdout(Stdio::null())
            .spawn()
            .expect("starts");
        let mut lines = BufReader::new(child.stderr.take().expect("stderr")).lines();
        let url = loop {
            let line = lines
                .next()
                .expect("the service printed its address")
                .expect("line");
            if let Some(a) = line.strip_prefix("preshape serving on ") {
                break a.trim().to_string();
            }
        };
        std::thread::spawn(move || for _ in lines {});
        Service { child, url }
    }
}

impl Service {
    /// The address it listens on.
    #[allow(dead_code)] // not every test binary that includes this module asks for it
    pub fn addr(&self) -> std::net::SocketAddr {
        self.url
            .trim_start_matches("http://")
            .parse()
            .expect("an address")
    }

    /// Its process id (for reading its memory).
    #[allow(dead_code)]
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// Kills it with SIGKILL, as a crash would, and reaps it.
    #[allow(dead_code)]
    pub fn kill(&mut self) {
        self.child.kill().expect("SIGKILL");
        self.child.wait().expect("reaped");
    }
}

impl Drop for Service {
    fn drop(&mut self) {
        self.child.kill().ok();
        self.child.wait().ok();
    }
}

/// A file of the repository, by its path from the root.
#[allow(dead_code)]
pub fn repo_file(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}
