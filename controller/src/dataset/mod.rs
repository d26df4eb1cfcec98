//! Datasets (contract section 5): a directory with `manifest.json` and `samples.jsonl`.

mod design;
mod design3d;
mod error;
mod generate;
mod info;
mod manifest;
mod sample;
mod sample3d;
mod shard;

pub use design::{aperture_of_spec, base_angle_for_aperture};
pub use design::{Design, MapKind, Ranges, DATASET_METHOD};
pub use design3d::{
    aperture_3d, proximal_for_aperture, scene_of as scene_3d_of, symmetric_preshape, ApertureCurve,
    Ranges3d,
};
pub use error::DatasetError;
pub use generate::{
    generate, label, label_3d, simulate_spec, simulate_spec_3d, GenerateOptions, Progress,
};
pub use info::{export_csv, info, Info};
pub use manifest::{merge, read_dataset, sha256_hex, Counts, Manifest, SCHEMA_VERSION};
pub use sample::{features, object_features, Sample, SampleResult};
pub use sample3d::{features_3d, Sample3dResult};
pub use shard::Shard;
