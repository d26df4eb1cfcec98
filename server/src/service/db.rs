//! The service's state that must survive a restart, in one embedded SQLite file
//! (`DATA_DIR/preshape.sqlite`): jobs with their progress, the model registry, and which model
//! answers each map.

use super::job_types::JobState;
use rusqlite::{params, Connection, OptionalExtension};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Mutex;

pub struct Db {
    conn: Mutex<Connection>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobRow {
    pub id: i64,
    pub kind: String,
    pub params: serde_json::Value,
    pub state: JobState,
    pub done: u64,
    pub total: u64,
    pub message: Option<String>,
    pub result: Option<serde_json::Value>,
    pub created: String,
    pub updated: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelRow {
    pub name: String,
    pub map: String,
    pub path: String,
    pub created: String,
}

fn now() -> String {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    format!("{:.3}", t.as_secs_f64())
}

type DbResult<T> = Result<T, rusqlite::Error>;

impl Db {
    pub fn open(path: &Path) -> DbResult<Db> {
        let conn = Connection::open(path)?;
        conn.execute_batch(
            "PRAGMA journal_mode = WAL;
             PRAGMA synchronous = NORMAL;
             CREATE TABLE IF NOT EXISTS jobs (
                 id INTEGER PRIMARY KEY AUTOINCREMENT,
                 kind TEXT NOT NULL,
                 params TEXT NOT NULL,
                 state TEXT NOT NULL,
                 done INTEGER NOT NULL DEFAULT 0,
                 total INTEGER NOT NULL DEFAULT 0,
                 message TEXT,
                 result TEXT,
                 created TEXT NOT NULL,
                 updated TEXT NOT NULL);
             CREATE TABLE IF NOT EXISTS models (
                 name TEXT PRIMARY KEY,
                 map TEXT NOT NULL,
                 path TEXT NOT NULL,
                 created TEXT NOT NULL);
             CREATE TABLE IF NOT EXISTS active (
                 map TEXT PRIMARY KEY,
                 name TEXT NOT NULL);",
        )?;
        Ok(Db {
            conn: Mutex::new(conn),
        })
    }

    fn with<T>(&self, f: impl FnOnce(&Connection) -> DbResult<T>) -> DbResult<T> {
        let conn = self.conn.lock().unwrap_or_else(|p| p.into_inner());
        f(&conn)
    }

    pub fn insert_job(&self, kind: &str, params: &serde_json::Value) -> DbResult<i64> {
        self.with(|c| {
            let t = now();
            c.execute(
                "INSERT INTO jobs (kind, params, state, created, updated) VALUES (?1, ?2, 'queued', ?3, ?3)",
                params![kind, params.to_string(), t],
            )?;
            Ok(c.last_insert_rowid())
        })
    }

    pub fn set_state(&self, id: i64, state: JobState, message: Option<&str>) -> DbResult<()> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET state = ?2, message = ?3, updated = ?4 WHERE id = ?1",
                params![id, state.name(), message, now()],
            )
            .map(|_| ())
        })
    }

    pub fn set_progress(&self, id: i64, done: u64, total: u64) -> DbResult<()> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET done = ?2, total = ?3, updated = ?4 WHERE id = ?1",
                params![id, done as i64, total as i64, now()],
            )
            .map(|_| ())
        })
    }

    pub fn finish(
        &self,
        id: i64,
        state: JobState,
        message: Option<&str>,
        result: Option<&serde_json::Value>,
    ) -> DbResult<()> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET state = ?2, message = ?3, result = ?4, updated = ?5 WHERE id = ?1",
                params![
                    id,
                    state.name(),
                    message,
                    result.map(|r| r.to_string()),
                    now()
                ],
            )
            .map(|_| ())
        })
    }

    fn job_of(row: &rusqlite::Row) -> DbResult<JobRow> {
        let params: String = row.get(2)?;
        let result: Option<String> = row.get(7)?;
        Ok(JobRow {
            id: row.get(0)?,
            kind: row.get(1)?,
            params: serde_json::from_str(&params).unwrap_or(serde_json::Value::Null),
            state: {
                let s: String = row.get(3)?;
                JobState::parse(&s).ok_or_else(|| {
                    rusqlite::Error::FromSqlConversionFailure(
                        3,
                        rusqlite::types::Type::Text,
                        format!("unknown job state '{s}'").into(),
                    )
                })?
            },
            done: row.get::<_, i64>(4)? as u64,
            total: row.get::<_, i64>(5)? as u64,
            message: row.get(6)?,
            result: result.and_then(|r| serde_json::from_str(&r).ok()),
            created: row.get(8)?,
            updated: row.get(9)?,
        })
    }

    const JOB_COLUMNS: &'static str =
        "id, kind, params, state, done, total, message, result, created, updated";

    pub fn job(&self, id: i64) -> DbResult<Option<JobRow>> {
        self.with(|c| {
            c.query_row(
                &format!("SELECT {} FROM jobs WHERE id = ?1", Self::JOB_COLUMNS),
                params![id],
                Self::job_of,
            )
            .optional()
        })
    }

    pub fn jobs(&self) -> DbResult<Vec<JobRow>> {
        self.with(|c| {
            let mut st = c.prepare(&format!(
                "SELECT {} FROM jobs ORDER BY id",
                Self::JOB_COLUMNS
            ))?;
            let rows = st.query_map([], Self::job_of)?;
            rows.collect()
        })
    }

    /// Jobs a restart must pick up again: queued ones and those that were running.
    pub fn unfinished_jobs(&self) -> DbResult<Vec<JobRow>> {
        Ok(self
            .jobs()?
            .into_iter()
            .filter(|j| j.state.unfinished())
            .collect())
    }

    pub fn upsert_model(&self, name: &str, map: &str, path: &str) -> DbResult<()> {
        self.with(|c| {
            c.execute(
                "INSERT INTO models (name, map, path, created) VALUES (?1, ?2, ?3, ?4)
                 ON CONFLICT(name) DO UPDATE SET map = ?2, path = ?3",
                params![name, map, path, now()],
            )
            .map(|_| ())
        })
    }

    pub fn models(&self) -> DbResult<Vec<ModelRow>> {
        self.with(|c| {
            let mut st = c.prepare("SELECT name, map, path, created FROM models ORDER BY name")?;
            let rows = st.query_map([], |r| {
                Ok(ModelRow {
                    name: r.get(0)?,
                    map: r.get(1)?,
                    path: r.get(2)?,
                    created: r.get(3)?,
                })
            })?;
            rows.collect()
        })
    }

    pub fn set_active(&self, map: &str, name: &str) -> DbResult<()> {
        self.with(|c| {
            c.execute(
                "INSERT INTO active (map, name) VALUES (?1, ?2) ON CONFLICT(map) DO UPDATE SET name = ?2",
                params![map, name],
            )
            .map(|_| ())
        })
    }

    pub fn active(&self, map: &str) -> DbResult<Option<String>> {
        self.with(|c| {
            c.query_row(
                "SELECT name FROM active WHERE map = ?1",
                params![map],
                |r| r.get(0),
            )
            .optional()
        })
    }
}
