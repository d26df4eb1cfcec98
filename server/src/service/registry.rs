//! The model registry: checkpoints under `DATA_DIR/models/NAME`, recorded in the database, one
//! active per map. Switching swaps an `Arc`, so a request in flight finishes on the model it
//! started with while new requests get the new one.

use super::db::Db;
use super::problem::Problem;
use controller::dataset::MapKind;
use controller::model::{Checkpoint, Ensemble, Meta, Tandem, ENSEMBLE_FILE, TANDEM_FILE};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

/// In the committed models directory: which model each map starts with.
pub const DEFAULTS_FILE: &str = "defaults.json";

pub struct LoadedModel {
    pub name: String,
    /// The first 12 hex digits of the weights' sha256.
    pub version: String,
    pub checkpoint: Checkpoint,
}

pub struct Registry {
    db: Arc<Db>,
    dir: PathBuf,
    active: RwLock<BTreeMap<&'static str, Arc<LoadedModel>>>,
    /// Every forward surrogate ensemble found, for candidate search; a model uses the one
    /// trained on its own samples.
    surrogates: RwLock<Vec<Arc<Ensemble>>>,
    /// Every 3D forward surrogate found (its members name 3D fingers), with its directory's
    /// name: the 3D questions' model (since 0.4.11).
    surrogates_3d: RwLock<Vec<(String, Arc<Ensemble>)>>,
    /// Every tandem inverse found, for the `tandem` mode; likewise paired by samples.
    tandems: RwLock<Vec<Arc<Tandem>>>,
}

/// A dataset or model name: letters, digits, `.`, `_`, `-`, starting with a letter or digit,
/// at most 64 characters; so it cannot leave the data directory.
pub fn safe_name<'a>(field: &str, name: &'a str) -> Result<&'a str, Problem> {
    let ok = !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphanumeric())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
        && !name.contains("..");
    if ok {
        Ok(name)
    } else {
        Err(Problem::unprocessable(
            field,
            format!("'{name}' is not a valid name: use 1-64 letters, digits, '.', '_' or '-', starting with a letter or digit, without '..'"),
        ))
    }
}

fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let kind = e.file_type()?;
        if kind.is_file() {
            std::fs::copy(e.path(), to.join(e.file_name()))?;
        } else if kind.is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()))?;
        }
    }
    Ok(())
}

impl Registry {
    pub fn new(db: Arc<Db>, dir: PathBuf) -> Self {
        Registry {
            db,
            dir,
            active: RwLock::new(BTreeMap::new()),
            surrogates: RwLock::new(Vec::new()),
            surrogates_3d: RwLock::new(Vec::new()),
            tandems: RwLock::new(Vec::new()),
        }
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Copies the committed default checkpoints in, registers every checkpoint in the models
    /// directory, and activates the recorded model of each map (or the default).
    pub fn bootstrap(&self, defaults: Option<&Path>) -> Result<(), String> {
        std::fs::create_dir_all(&self.dir).map_err(|e| format!("{}: {e}", self.dir.display()))?;
        let mut default_names: BTreeMap<String, String> = BTreeMap::new();
        if let Some(defaults) = defaults.filter(|d| d.is_dir()) {
            // `defaults.json` names the model each map starts with, `{"preshape": NAME, ..}`;
            // without it, a map's only committed inverse model.
            let chosen: BTreeMap<String, String> =
                match std::fs::read_to_string(defaults.join(DEFAULTS_FILE)) {
                    Ok(text) => serde_json::from_str(&text)
                        .map_err(|e| format!("{}: {e}", defaults.join(DEFAULTS_FILE).display()))?,
                    Err(_) => BTreeMap::new(),
                };
            let entries =
                std::fs::read_dir(defaults).map_err(|e| format!("{}: {e}", defaults.display()))?;
            for e in entries.flatten() {
                let meta = Meta::read(&e.path()).ok();
                let ensemble =
                    e.path().join(ENSEMBLE_FILE).exists() || e.path().join(TANDEM_FILE).exists();
                if meta.is_none() && !ensemble {
                    continue;
                }
                let name = e.file_name().to_string_lossy().into_owned();
                let target = self.dir.join(&name);
                if !target.exists() {
                    copy_dir(&e.path(), &target)
                        .map_err(|err| format!("{}: {err}", target.display()))?;
                }
                if let Some(meta) = meta {
                    let map = meta.schema.map.name();
                    if chosen.get(map).is_none_or(|c| *c == name) {
                        default_names.insert(map.into(), name);
                    }
                }
            }
        }
        let entries =
            std::fs::read_dir(&self.dir).map_err(|e| format!("{}: {e}", self.dir.display()))?;
        for e in entries.flatten() {
            if e.path().join(ENSEMBLE_FILE).exists() {
                match Ensemble::load(&e.path()) {
                    Ok(ens) if ens.members[0].meta.fingers_3d.is_some() => self
                        .surrogates_3d
                        .write()
                        .unwrap_or_else(|p| p.into_inner())
                        .push((e.file_name().to_string_lossy().into_owned(), Arc::new(ens))),
                    Ok(ens) => self
                        .surrogates
                        .write()
                        .unwrap_or_else(|p| p.into_inner())
                        .push(Arc::new(ens)),
                    Err(err) => {
                        tracing::warn!("surrogate {} not loaded: {err}", e.path().display())
                    }
                }
                continue;
            }
            if e.path().join(TANDEM_FILE).exists() {
                match Tandem::load(&e.path()) {
                    Ok(t) => self
                        .tandems
                        .write()
                        .unwrap_or_else(|p| p.into_inner())
                        .push(Arc::new(t)),
                    Err(err) => tracing::warn!("tandem {} not loaded: {err}", e.path().display()),
                }
                continue;
            }
            if let Ok(meta) = Meta::read(&e.path()) {
                // A 3D inverse MLP (since 0.4.12) answers no 2D question, and the service
                // answers 3D questions by the 3D surrogates' search: it is not listed.
                if meta.fingers_3d.is_some() {
                    continue;
                }
                let name = e.file_name().to_string_lossy().into_owned();
                self.db
                    .upsert_model(
                        &name,
                        meta.schema.map.name(),
                        &e.path().display().to_string(),
                    )
                    .map_err(|err| err.to_string())?;
            }
        }
        for map in [MapKind::Preshape, MapKind::Approach] {
            let recorded = self.db.active(map.name()).map_err(|e| e.to_string())?;
            let Some(name) = recorded.or_else(|| default_names.get(map.name()).cloned()) else {
                continue;
            };
            if let Err(p) = self.activate(&name) {
                tracing::warn!(
                    "cannot activate model {name} for the {} map: {}",
                    map.name(),
                    p.detail
                );
            }
        }
        Ok(())
    }

    /// Registers a checkpoint directory under its name (not activated).
    pub fn register(&self, name: &str, dir: &Path) -> Result<(), Problem> {
        let meta = Meta::read(dir).map_err(|e| Problem::unprocessable("model", e.to_string()))?;
        self.db
            .upsert_model(name, meta.schema.map.name(), &dir.display().to_string())
            .map_err(|e| Problem::internal(e.to_string()))
    }

    /// Loads a registered model (checking it whole) and makes it the active one of its map.
    pub fn activate(&self, name: &str) -> Result<Arc<LoadedModel>, Problem> {
        safe_name("name", name)?;
        let row = self
            .db
            .models()
            .map_err(|e| Problem::internal(e.to_string()))?
            .into_iter()
            .find(|m| m.name == name)
            .ok_or_else(|| Problem::not_found(format!("no model named '{name}'")))?;
        let checkpoint = Checkpoint::load(Path::new(&row.path)).map_err(|e| {
            Problem::unprocessable("name", format!("model '{name}' cannot be loaded: {e}"))
        })?;
        let map = checkpoint.meta.schema.map.name();
        let model = Arc::new(LoadedModel {
            name: name.to_string(),
            version: checkpoint.meta.weights_sha256.chars().take(12).collect(),
            checkpoint,
        });
        self.db
            .set_active(map, name)
            .map_err(|e| Problem::internal(e.to_string()))?;
        self.active
            .write()
            .unwrap_or_else(|p| p.into_inner())
            .insert(map, model.clone());
        Ok(model)
    }

    /// The surrogate trained on the same samples as `model` (same map, same samples'
    /// sha256): a surrogate of other samples, another method or preset, would steer the search
    /// by another simulator's moments.
    pub fn surrogate_for(&self, model: &LoadedModel) -> Option<Arc<Ensemble>> {
        let meta = &model.checkpoint.meta;
        self.surrogates
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .find(|e| {
                e.meta.map == meta.schema.map
                    && e.members
                        .iter()
                        .all(|m| m.meta.dataset.samples_sha256 == meta.dataset.samples_sha256)
            })
            .cloned()
    }

    /// The 3D surrogate of `map`, with its name: the first found in name order.
    pub fn surrogate_3d(&self, map: MapKind) -> Option<(String, Arc<Ensemble>)> {
        self.surrogates_3d
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .filter(|(_, e)| e.meta.map == map)
            .min_by(|a, b| a.0.cmp(&b.0))
            .cloned()
    }

    /// The tandem inverse trained on the same samples as `model`.
    pub fn tandem_for(&self, model: &LoadedModel) -> Option<Arc<Tandem>> {
        let meta = &model.checkpoint.meta;
        self.tandems
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .find(|t| {
                t.meta.map == meta.schema.map
                    && t.meta.dataset_samples_sha256 == meta.dataset.samples_sha256
            })
            .cloned()
    }

    pub fn active(&self, map: MapKind) -> Option<Arc<LoadedModel>> {
        self.active
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .get(map.name())
            .cloned()
    }

    /// Every registered model with its test metrics, evaluation summary (when its directory
    /// holds one) and whether it is active.
    pub fn list(&self) -> Result<super::views::ModelList, Problem> {
        let rows = self
            .db
            .models()
            .map_err(|e| Problem::internal(e.to_string()))?;
        let active = self.active.read().unwrap_or_else(|p| p.into_inner());
        let models = rows
            .iter()
            .map(|r| {
                let dir = Path::new(&r.path);
                let meta = Meta::read(dir).ok();
                let evaluation = std::fs::read_to_string(dir.join("evaluation.json"))
                    .ok()
                    .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
                    .map(|v| v["summary"].clone());
                let is_active = active.get(r.map.as_str()).is_some_and(|m| m.name == r.name);
                super::views::ModelView {
                    name: r.name.clone(),
                    map: r.map.clone(),
                    active: is_active,
                    version: meta
                        .as_ref()
                        .map(|m| m.weights_sha256.chars().take(12).collect()),
                    target: meta.as_ref().map(|m| m.schema.target.name().to_string()),
                    dataset: meta.as_ref().map(|m| m.dataset.path.clone()),
                    test_metrics: meta.as_ref().map(|m| m.test_metrics.clone()),
                    evaluation,
                    loadable: meta.is_some(),
                }
            })
            .collect();
        Ok(super::views::ModelList { models })
    }
}
