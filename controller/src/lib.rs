//! preshape's learning side (thesis chapter 5): datasets of simulated approaches for the two
//! inverse maps, and (next) the burn MLPs trained on them.
//!
//! The key design decision of the datasets: every sample is one forward simulation stored in
//! full (its scene, its flat features and its result summary), and the sampling design is a
//! pure function of `(map, seed, count)`, so a dataset can be generated in any order, in shards
//! or after an interruption and still come out byte for byte the same.

pub mod dataset;
