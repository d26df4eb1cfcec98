//! Learning a map: the feature schema of each map, the networks (the inverse MLP, the forward
//! surrogate ensemble, the tandem inverse), their training and their checkpoints, and the
//! surrogate's differentiable objective over an answer's free variables. Nothing here answers
//! a query; [`super::answer`] does, on top of this.

pub(crate) mod checkpoint;
pub(crate) mod config;
pub(crate) mod curve;
pub(crate) mod free;
pub(crate) mod mlp;
pub(crate) mod normalise;
pub(crate) mod objective;
pub(crate) mod objective3d;
pub(crate) mod schema;
pub(crate) mod surrogate;
pub(crate) mod tandem;
pub(crate) mod tandem3d;
pub(crate) mod train;
