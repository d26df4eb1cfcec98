//! The bounded simulation pool: `workers` simulations at once, `queue` more waiting, and a
//! clear "busy" beyond that. Simulations run on tokio's blocking threads, never on the async
//! ones; each can be stopped at its deadline between two time steps.

use super::problem::Problem;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::sync::Semaphore;

pub struct SimPool {
    workers: Arc<Semaphore>,
    admission: Arc<Semaphore>,
    capacity: usize,
    waiting: AtomicUsize,
    running: AtomicUsize,
}

impl SimPool {
    pub fn new(workers: usize, queue: usize) -> Self {
        let workers = workers.max(1);
        SimPool {
            workers: Arc::new(Semaphore::new(workers)),
            admission: Arc::new(Semaphore::new(workers + queue)),
            capacity: workers + queue,
            waiting: AtomicUsize::new(0),
            running: AtomicUsize::new(0),
        }
    }

    /// Requests waiting for a worker.
    pub fn queue_depth(&self) -> usize {
        self.waiting.load(Ordering::Relaxed)
    }
    pub fn running(&self) -> usize {
        self.running.load(Ordering::Relaxed)
    }
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Runs `job` on a worker; `job` gets the deadline to stop at. Refused at once with 503 when
    /// the pool and its queue are full.
    pub async fn run<T, F>(&self, timeout: Duration, job: F) -> Result<T, Problem>
    where
        T: Send + 'static,
        F: FnOnce(Instant) -> T + Send + 'static,
    {
        let deadline = Instant::now() + timeout;
        let _admitted = self
            .admission
            .clone()
            .try_acquire_owned()
            .map_err(|_| Problem::busy(2))?;
        self.waiting.fetch_add(1, Ordering::Relaxed);
        let worker = tokio::time::timeout(timeout, self.workers.clone().acquire_owned()).await;
        self.waiting.fetch_sub(1, Ordering::Relaxed);
        let _worker = match worker {
            Ok(Ok(w)) => w,
            Ok(Err(_)) => return Err(Problem::unavailable("the simulation pool is shut down")),
            Err(_) => {
                return Err(Problem::timeout(format!(
                    "no simulation worker became free within {} s",
                    timeout.as_secs_f64()
                )))
            }
        };
        self.running.fetch_add(1, Ordering::Relaxed);
        let out = tokio::task::spawn_blocking(move || job(deadline)).await;
        self.running.fetch_sub(1, Ordering::Relaxed);
        out.map_err(|e| Problem::internal(format!("the simulation task failed: {e}")))
    }
}
