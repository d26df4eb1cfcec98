//! preshape's learning side (thesis chapter 5): datasets of simulated approaches for the two
//! inverse maps, and the burn MLPs trained on them.
//!
//! The key design decisions: every sample is one forward simulation stored in full (its scene,
//! its flat features and its result summary), and the sampling design is a pure function of
//! `(map, seed, count)`, so a dataset can be generated in any order, in shards or after an
//! interruption and still come out byte for byte the same. A model reads its inputs through one
//! feature schema for training and serving alike, and its answers are judged only by
//! re-simulating them.

pub mod dataset;
pub mod model;
