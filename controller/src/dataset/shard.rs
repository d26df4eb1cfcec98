//! A share of a dataset's design: `--shard I/N` computes the samples `k` with `k mod N = I`.

use super::error::DatasetError;
use serde::{Deserialize, Serialize};

/// Share `index` of `count` (0-based): samples `k` with `k % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Parses `I/N` with `0 <= I < N`.
    pub fn parse(s: &str) -> Result<Shard, DatasetError> {
        let bad = || DatasetError::invalid("--shard", format!("'{s}' is not I/N with 0 <= I < N"));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    pub(super) fn contains(&self, k: usize) -> bool {
        k % self.count == self.index
    }
}
