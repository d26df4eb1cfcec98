//! What a model reads and writes: named physical columns, how each is encoded for the network,
//! and the queries and answers of the two inverse maps (thesis section 5.1). The same functions
//! turn a dataset sample and a live query into inputs, so training and serving cannot drift.

use crate::dataset::{base_angle_for_aperture, object_features, MapKind, Sample, SampleResult};
use crate::model::error::ModelError;
use serde::{Deserialize, Serialize};
use sim::scene::spec::{HandSpec, ObjectSpec, PalmSpec};
use sim::units::Real;
use std::collections::BTreeMap;

/// Which simulated quantity the "desired moment" means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Target {
    /// Mean moment on the object over the whole approach (N m per metre of depth): the
    /// quantity that converges with resolution (docs/accuracy-and-cost.md).
    MeanMomentZ,
    /// The result's end-window `moment_z`; it rings acoustically and scatters between
    /// resolutions, so it is a poor training target.
    MomentZ,
    /// Time integral of the moment over the approach (N m s per metre).
    AngularImpulseZ,
    /// (since 0.4.10) The mean moment *vector* on the object over the approach (N m), the
    /// quantity 3D datasets learn; of a 2D sample it is its z component.
    MeanMoment,
}

impl Target {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "mean_moment_z" => Some(Target::MeanMomentZ),
            "moment_z" => Some(Target::MomentZ),
            "angular_impulse_z" => Some(Target::AngularImpulseZ),
            "mean_moment" => Some(Target::MeanMoment),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Target::MeanMomentZ => "mean_moment_z",
            Target::MomentZ => "moment_z",
            Target::AngularImpulseZ => "angular_impulse_z",
            Target::MeanMoment => "mean_moment",
        }
    }
    /// The quantity in a simulated result.
    pub fn of(self, r: &SampleResult) -> Real {
        match self {
            Target::MeanMomentZ | Target::MeanMoment => r.mean_moment_z,
            Target::MomentZ => r.moment_z,
            Target::AngularImpulseZ => r.angular_impulse_z,
        }
    }
}

/// How a physical column becomes network columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Encoding {
    /// One column, standardised.
    Linear,
    /// An angle in degrees as `(cos, sin)`, so that 359 and 1 degrees are neighbours; decoded
    /// with `atan2`.
    Angle,
}

impl Encoding {
    fn width(self) -> usize {
        match self {
            Encoding::Linear => 1,
            Encoding::Angle => 2,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Column {
    pub name: String,
    pub encoding: Encoding,
}

fn col(name: &str, encoding: Encoding) -> Column {
    Column {
        name: name.into(),
        encoding,
    }
}

/// What a network computes: an inverse map (desired moment -> hand parameters), or the forward
/// surrogate of the simulator (hand parameters -> moment and force) that candidate search
/// descends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    #[default]
    Inverse,
    Forward,
}

/// The feature schema of a model: recorded in its checkpoint and checked on every load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FeatureSchema {
    pub version: u32,
    #[serde(default)]
    pub role: Role,
    pub map: MapKind,
    pub target: Target,
    pub inputs: Vec<Column>,
    pub outputs: Vec<Column>,
}

/// Bump when the columns or their meaning change.
pub const SCHEMA_VERSION: u32 = 1;

const OBJECT_COLUMNS: [&str; 6] = [
    "object_circle",
    "object_width",
    "object_height",
    "object_x",
    "object_y",
    "object_angle_deg",
];

/// The forward surrogate's inputs: everything a simulated sample varies.
pub const FORWARD_INPUTS: [&str; 13] = [
    "object_circle",
    "object_width",
    "object_height",
    "object_x",
    "object_y",
    "object_angle_deg",
    "palm_x",
    "palm_y",
    "approach_deg",
    "t1_deg",
    "t2_deg",
    "t3_deg",
    "t4_deg",
];

/// The 3D forward surrogate's inputs before the fingers' joints (the features of
/// [`crate::dataset::features_3d`]): the cube, the wrist relative to its centre, the palm's
/// orientation.
pub const FORWARD_INPUTS_3D: [&str; 10] = [
    "cube_edge",
    "cube_roll_deg",
    "cube_pitch_deg",
    "cube_yaw_deg",
    "palm_dx",
    "palm_dy",
    "palm_dz",
    "palm_roll_deg",
    "palm_pitch_deg",
    "palm_yaw_deg",
];

/// The 3D forward surrogate's outputs: the mean moment vector's components (N m).
pub const MOMENT_COLUMNS_3D: [&str; 3] = ["mean_moment_x", "mean_moment_y", "mean_moment_z"];

impl FeatureSchema {
    /// The 3D forward surrogate (since 0.4.10): everything a 3D sample varies to the mean
    /// moment vector. For the preshape map, each finger's proximal and distal angle by its
    /// name; for the approach map (since 0.4.12), whose samples close one symmetric preshape
    /// (every finger at `[s a, -s b]`, [`crate::dataset::symmetric_preshape`]), the aperture
    /// and the first finger's distal angle (`-b` on the fingers' side), which fix every
    /// joint. The angles vary over a few tens of degrees, so they are linear columns.
    pub fn forward_3d(map: MapKind, fingers: &[String]) -> Self {
        let mut inputs: Vec<Column> = FORWARD_INPUTS_3D
            .iter()
            .map(|c| col(c, Encoding::Linear))
            .collect();
        match map {
            MapKind::Preshape => {
                for f in fingers {
                    inputs.push(col(&format!("{f}_proximal_deg"), Encoding::Linear));
                    inputs.push(col(&format!("{f}_distal_deg"), Encoding::Linear));
                }
            }
            MapKind::Approach => {
                inputs.push(col("aperture", Encoding::Linear));
                if let Some(first) = fingers.first() {
                    inputs.push(col(&format!("{first}_distal_deg"), Encoding::Linear));
                }
            }
        }
        FeatureSchema {
            version: SCHEMA_VERSION,
            role: Role::Forward,
            map,
            target: Target::MeanMoment,
            inputs,
            outputs: MOMENT_COLUMNS_3D
                .iter()
                .map(|c| col(c, Encoding::Linear))
                .collect(),
        }
    }

    /// The 3D inverse MLP (since 0.4.12): the desired mean moment vector (`mean_moment_x`,
    /// `_y`, `_z`) and what the question gives to what it asks. For the preshape map the cube
    /// and the palm's pose to every finger's two joints; for the approach map the cube and the
    /// first finger's distal angle to the wrist's offset, the palm's orientation and the
    /// aperture: the columns the forward surrogate of the same map reads, split the same way.
    pub fn inverse_3d(map: MapKind, fingers: &[String]) -> Self {
        let forward = Self::forward_3d(map, fingers);
        let asked = |name: &str| match map {
            MapKind::Preshape => name.ends_with("_proximal_deg") || name.ends_with("_distal_deg"),
            MapKind::Approach => name.starts_with("palm_") || name == "aperture",
        };
        let (outputs, given): (Vec<Column>, Vec<Column>) =
            forward.inputs.into_iter().partition(|c| asked(&c.name));
        let mut inputs: Vec<Column> = MOMENT_COLUMNS_3D
            .iter()
            .map(|c| col(c, Encoding::Linear))
            .collect();
        inputs.extend(given);
        FeatureSchema {
            version: SCHEMA_VERSION,
            role: Role::Inverse,
            map,
            target: Target::MeanMoment,
            inputs,
            outputs,
        }
    }

    /// The schema of a 3D model of `role` for `map`.
    pub fn for_role_3d(role: Role, map: MapKind, fingers: &[String]) -> Self {
        match role {
            Role::Forward => Self::forward_3d(map, fingers),
            Role::Inverse => Self::inverse_3d(map, fingers),
        }
    }

    pub fn for_role(role: Role, map: MapKind, target: Target) -> Self {
        match role {
            Role::Inverse => Self::for_map(map, target),
            Role::Forward => {
                let inputs: Vec<Column> = FORWARD_INPUTS
                    .iter()
                    .map(|c| {
                        let e = if *c == "approach_deg" {
                            Encoding::Angle
                        } else {
                            Encoding::Linear
                        };
                        col(c, e)
                    })
                    .collect();
                FeatureSchema {
                    version: SCHEMA_VERSION,
                    role,
                    map,
                    target,
                    inputs,
                    outputs: vec![
                        col("moment", Encoding::Linear),
                        col("force_x", Encoding::Linear),
                        col("force_y", Encoding::Linear),
                    ],
                }
            }
        }
    }

    /// The physical inputs and outputs of a sample for this schema's network.
    pub fn row_of(&self, s: &Sample) -> Option<(Vec<Real>, Vec<Real>)> {
        match self.role {
            Role::Inverse if self.target == Target::MeanMoment => {
                let r = s.result_3d.as_ref()?;
                let inputs = self
                    .inputs
                    .iter()
                    .map(
                        |c| match MOMENT_COLUMNS_3D.iter().position(|m| *m == c.name) {
                            Some(k) => Some(r.mean_moment[k]),
                            None => s.features.get(&c.name).copied(),
                        },
                    )
                    .collect::<Option<Vec<Real>>>()?;
                let outputs = self
                    .outputs
                    .iter()
                    .map(|c| s.features.get(&c.name).copied())
                    .collect::<Option<Vec<Real>>>()?;
                Some((inputs, outputs))
            }
            Role::Inverse => {
                let q = self.query_of(s)?;
                Some((self.input_values(&q).ok()?, self.output_values(s)?))
            }
            Role::Forward if self.target == Target::MeanMoment => {
                let r = s.result_3d.as_ref()?;
                let inputs = self
                    .inputs
                    .iter()
                    .map(|c| s.features.get(&c.name).copied())
                    .collect::<Option<Vec<Real>>>()?;
                Some((inputs, r.mean_moment.to_vec()))
            }
            Role::Forward => {
                let r = s.result.as_ref()?;
                let inputs = self
                    .inputs
                    .iter()
                    .map(|c| s.features.get(&c.name).copied())
                    .collect::<Option<Vec<Real>>>()?;
                Some((inputs, vec![self.target.of(r), r.force[0], r.force[1]]))
            }
        }
    }

    pub fn for_map(map: MapKind, target: Target) -> Self {
        let mut inputs = vec![col("desired", Encoding::Linear)];
        inputs.extend(OBJECT_COLUMNS.iter().map(|c| col(c, Encoding::Linear)));
        let outputs = match map {
            MapKind::Preshape => {
                inputs.push(col("palm_x", Encoding::Linear));
                inputs.push(col("palm_y", Encoding::Linear));
                inputs.push(col("approach_deg", Encoding::Angle));
                ["t1_deg", "t2_deg", "t3_deg", "t4_deg"]
                    .iter()
                    .map(|c| col(c, Encoding::Linear))
                    .collect()
            }
            MapKind::Approach => {
                inputs.push(col("t2_deg", Encoding::Linear));
                inputs.push(col("t4_deg", Encoding::Linear));
                vec![
                    col("palm_x", Encoding::Linear),
                    col("palm_y", Encoding::Linear),
                    col("approach_deg", Encoding::Angle),
                    col("aperture", Encoding::Linear),
                ]
            }
        };
        FeatureSchema {
            version: SCHEMA_VERSION,
            role: Role::Inverse,
            map,
            target,
            inputs,
            outputs,
        }
    }

    pub fn input_width(&self) -> usize {
        self.inputs.iter().map(|c| c.encoding.width()).sum()
    }
    pub fn output_width(&self) -> usize {
        self.outputs.iter().map(|c| c.encoding.width()).sum()
    }

    /// The physical input values of a query, in schema order.
    pub fn input_values(&self, q: &Query) -> Result<Vec<Real>, ModelError> {
        let map = q.map();
        if map != self.map {
            return Err(ModelError::invalid(
                "map",
                format!(
                    "the model answers the {} map, the query is for the {} map",
                    self.map.name(),
                    map.name()
                ),
            ));
        }
        let mut named = object_features(q.object());
        named.insert("desired".into(), q.desired());
        match q {
            Query::Preshape { palm, .. } => {
                named.insert("palm_x".into(), palm.position[0]);
                named.insert("palm_y".into(), palm.position[1]);
                named.insert("approach_deg".into(), palm.approach_deg);
            }
            Query::Approach { joints_deg, .. } => {
                named.insert("t2_deg".into(), joints_deg[1]);
                named.insert("t4_deg".into(), joints_deg[3]);
            }
        }
        self.inputs
            .iter()
            .map(|c| {
                let v = named.get(&c.name).copied().ok_or_else(|| {
                    ModelError::invalid(&c.name, "missing from the query".to_string())
                })?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(ModelError::invalid(&c.name, "must be a finite number"))
                }
            })
            .collect()
    }

    /// The physical output values a sample's scene holds, in schema order.
    pub fn output_values(&self, s: &Sample) -> Option<Vec<Real>> {
        self.outputs
            .iter()
            .map(|c| s.features.get(&c.name).copied())
            .collect()
    }

    /// Encodes physical values of `columns` into network columns.
    pub fn encode(columns: &[Column], values: &[Real]) -> Vec<f32> {
        let mut out = Vec::with_capacity(values.len() + 2);
        for (c, v) in columns.iter().zip(values) {
            match c.encoding {
                Encoding::Linear => out.push(*v as f32),
                Encoding::Angle => {
                    let r = v.to_radians();
                    out.push(r.cos() as f32);
                    out.push(r.sin() as f32);
                }
            }
        }
        out
    }

    /// Decodes network columns of `columns` back into physical values.
    pub fn decode(columns: &[Column], encoded: &[f32]) -> Vec<Real> {
        let mut out = Vec::with_capacity(columns.len());
        let mut k = 0;
        for c in columns {
            match c.encoding {
                Encoding::Linear => {
                    out.push(encoded[k] as Real);
                    k += 1;
                }
                Encoding::Angle => {
                    let (cos, sin) = (encoded[k] as Real, encoded[k + 1] as Real);
                    out.push(sin.atan2(cos).to_degrees());
                    k += 2;
                }
            }
        }
        out
    }

    /// The query a dataset sample answers: its own simulated target as the desired moment.
    pub fn query_of(&self, s: &Sample) -> Option<Query> {
        let scene = s.scene.as_ref()?;
        let object = scene.object.clone()?;
        let hand = scene.hand.as_ref()?;
        let desired = self.target.of(s.result.as_ref()?);
        Some(match self.map {
            MapKind::Preshape => Query::Preshape {
                desired,
                object,
                palm: hand.palm.clone(),
            },
            MapKind::Approach => Query::Approach {
                desired,
                object,
                joints_deg: hand.joints_deg,
            },
        })
    }
}

/// A question to one of the inverse maps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "map", rename_all = "snake_case")]
pub enum Query {
    /// Case 1: which joint angles give `desired` from this palm pose.
    Preshape {
        desired: Real,
        object: ObjectSpec,
        palm: PalmSpec,
    },
    /// Case 2: from where, at what approach angle and aperture, should this preshape close.
    Approach {
        desired: Real,
        object: ObjectSpec,
        joints_deg: [Real; 4],
    },
}

impl Query {
    pub fn map(&self) -> MapKind {
        match self {
            Query::Preshape { .. } => MapKind::Preshape,
            Query::Approach { .. } => MapKind::Approach,
        }
    }
    pub fn desired(&self) -> Real {
        match self {
            Query::Preshape { desired, .. } | Query::Approach { desired, .. } => *desired,
        }
    }
    /// The same question for another moment.
    pub fn with_desired(&self, moment: Real) -> Query {
        let mut q = self.clone();
        match &mut q {
            Query::Preshape { desired, .. } | Query::Approach { desired, .. } => *desired = moment,
        }
        q
    }
    pub fn object(&self) -> &ObjectSpec {
        match self {
            Query::Preshape { object, .. } | Query::Approach { object, .. } => object,
        }
    }
}

/// A model's answer, as a hand ready to simulate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Answer {
    /// The outputs in schema order (degrees and metres).
    pub outputs: BTreeMap<String, Real>,
    /// The hand the answer describes: the trained hand geometry at the recommended pose.
    pub hand: HandSpec,
}

impl Answer {
    /// Builds the hand of an answer from the decoded outputs. The approach map's aperture sets
    /// the base angles of the query's preshape (its distal bends and base asymmetry kept).
    pub fn from_outputs(
        schema: &FeatureSchema,
        query: &Query,
        template: &HandSpec,
        values: &[Real],
    ) -> Result<Answer, ModelError> {
        let outputs: BTreeMap<String, Real> = schema
            .outputs
            .iter()
            .map(|c| c.name.clone())
            .zip(values.iter().copied())
            .collect();
        let get = |k: &str| outputs.get(k).copied().unwrap_or(0.0);
        let mut hand = template.clone();
        match query {
            Query::Preshape { palm, .. } => {
                hand.palm.position = palm.position;
                hand.palm.approach_deg = palm.approach_deg;
                hand.joints_deg = [get("t1_deg"), get("t2_deg"), get("t3_deg"), get("t4_deg")];
            }
            Query::Approach { joints_deg, .. } => {
                hand.palm.position = [get("palm_x"), get("palm_y")];
                hand.palm.approach_deg = get("approach_deg");
                let bend = 0.5 * (joints_deg[3] - joints_deg[1]);
                let asym = 0.5 * (joints_deg[0] + joints_deg[2]);
                let aperture = get("aperture");
                let a = base_angle_for_aperture(&hand, bend, aperture).ok_or_else(|| {
                    ModelError::invalid(
                        "aperture",
                        format!(
                            "the recommended aperture {aperture:.3} m is out of reach for distal bend {bend:.1} deg"
                        ),
                    )
                })?;
                hand.joints_deg = [a + asym, joints_deg[1], -(a - asym), joints_deg[3]];
            }
        }
        Ok(Answer { outputs, hand })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 359 and 1 degrees encode to neighbouring points, and decoding inverts encoding.
    #[test]
    fn angles_wrap() {
        let cols = [col("a", Encoding::Angle)];
        let e359 = FeatureSchema::encode(&cols, &[359.0]);
        let e1 = FeatureSchema::encode(&cols, &[1.0]);
        let e180 = FeatureSchema::encode(&cols, &[180.0]);
        let d = |a: &[f32], b: &[f32]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
        assert!(d(&e359, &e1) < 0.04, "{}", d(&e359, &e1));
        assert!(d(&e1, &e180) > 1.9);
        let back = FeatureSchema::decode(&cols, &FeatureSchema::encode(&cols, &[-93.5]));
        assert!((back[0] + 93.5).abs() < 1e-4, "{back:?}");
    }

    #[test]
    fn widths_count_angle_columns_twice() {
        let s = FeatureSchema::for_map(MapKind::Preshape, Target::MeanMomentZ);
        assert_eq!(s.inputs.len(), 10);
        assert_eq!(s.input_width(), 11);
        assert_eq!(s.output_width(), 4);
        let a = FeatureSchema::for_map(MapKind::Approach, Target::MeanMomentZ);
        assert_eq!(a.output_width(), 5);
    }

    #[test]
    fn a_query_for_the_other_map_is_refused() {
        let s = FeatureSchema::for_map(MapKind::Preshape, Target::MeanMomentZ);
        let q = Query::Approach {
            desired: 0.1,
            object: ObjectSpec::default(),
            joints_deg: [55.0, -55.0, -55.0, 55.0],
        };
        let e = s.input_values(&q).expect_err("wrong map");
        assert!(e.to_string().contains("map"), "{e}");
    }
}
