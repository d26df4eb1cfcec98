//! The preshape service: the HTTP API, its jobs, model registry and simulation pool. The
//! command line, its benchmarks and their loopback client live in the `preshape` binary.

pub mod service;
