//! `GET /metrics` in the Prometheus text format: requests and latencies per endpoint, the
//! simulations run, the pool's queue, and the re-simulation error of recommendations.

use prometheus_client::encoding::text::encode;
use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{exponential_buckets, Histogram};
use prometheus_client::registry::Registry;

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct RequestLabels {
    pub endpoint: String,
    pub status: u16,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct EndpointLabels {
    pub endpoint: String,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct PresetLabels {
    pub map: String,
    pub preset: String,
}

pub struct Metrics {
    registry: Registry,
    pub requests: Family<RequestLabels, Counter>,
    pub latency: Family<EndpointLabels, Histogram>,
    pub simulations: Counter,
    pub queue_depth: Gauge,
    pub running: Gauge,
    pub resim_rel_error: Family<PresetLabels, Histogram>,
}

impl Default for Metrics {
    fn default() -> Self {
        let mut registry = Registry::with_prefix("preshape");
        let requests = Family::<RequestLabels, Counter>::default();
        let latency = Family::<EndpointLabels, Histogram>::new_with_constructor(|| {
            Histogram::new(exponential_buckets(0.0005, 2.0, 18))
        });
        let simulations = Counter::default();
        let queue_depth = Gauge::default();
        let running = Gauge::default();
        let resim_rel_error = Family::<PresetLabels, Histogram>::new_with_constructor(|| {
            Histogram::new(exponential_buckets(0.01, 2.0, 10))
        });
        registry.register(
            "requests",
            "HTTP requests by endpoint and status",
            requests.clone(),
        );
        registry.register(
            "request_duration_seconds",
            "HTTP request latency by endpoint",
            latency.clone(),
        );
        registry.register(
            "simulations",
            "Simulations run by the service",
            simulations.clone(),
        );
        registry.register(
            "pool_queue_depth",
            "Simulation requests waiting for a worker",
            queue_depth.clone(),
        );
        registry.register("pool_running", "Simulations running now", running.clone());
        registry.register(
            "resimulation_relative_error",
            "Relative error between desired and re-simulated moment of recommendations",
            resim_rel_error.clone(),
        );
        Metrics {
            registry,
            requests,
            latency,
            simulations,
            queue_depth,
            running,
            resim_rel_error,
        }
    }
}

impl Metrics {
    pub fn render(&self) -> String {
        let mut out = String::new();
        if encode(&mut out, &self.registry).is_err() {
            out.clear();
        }
        out
    }
}
