//! Per-column standardisation, fitted on the training split only and stored in the checkpoint.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Standardiser {
    pub mean: Vec<f32>,
    pub std: Vec<f32>,
}

impl Standardiser {
    /// Mean and standard deviation of each column of `rows`; a constant column gets a
    /// deviation of 1 so it passes through centred instead of dividing by zero.
    pub fn fit(rows: &[Vec<f32>]) -> Self {
        let width = rows.first().map_or(0, Vec::len);
        let n = rows.len().max(1) as f64;
        let mut mean = vec![0.0f64; width];
        for r in rows {
            for (m, v) in mean.iter_mut().zip(r) {
                *m += *v as f64 / n;
            }
        }
        let mut var = vec![0.0f64; width];
        for r in rows {
            for ((s, v), m) in var.iter_mut().zip(r).zip(&mean) {
                *s += (*v as f64 - m).powi(2) / n;
            }
        }
        Standardiser {
            mean: mean.iter().map(|m| *m as f32).collect(),
            std: var
                .iter()
                .map(|v| if *v > 1e-12 { v.sqrt() as f32 } else { 1.0 })
                .collect(),
        }
    }

    pub fn apply(&self, row: &[f32]) -> Vec<f32> {
        row.iter()
            .zip(self.mean.iter().zip(&self.std))
            .map(|(v, (m, s))| (v - m) / s)
            .collect()
    }

    pub fn invert(&self, row: &[f32]) -> Vec<f32> {
        row.iter()
            .zip(self.mean.iter().zip(&self.std))
            .map(|(v, (m, s))| v * s + m)
            .collect()
    }

    pub fn width(&self) -> usize {
        self.mean.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standardised_columns_have_zero_mean_unit_deviation_and_invert() {
        let rows = vec![vec![1.0, 5.0], vec![3.0, 5.0], vec![5.0, 5.0]];
        let s = Standardiser::fit(&rows);
        let z: Vec<Vec<f32>> = rows.iter().map(|r| s.apply(r)).collect();
        let mean0: f32 = z.iter().map(|r| r[0]).sum::<f32>() / 3.0;
        let var0: f32 = z.iter().map(|r| r[0] * r[0]).sum::<f32>() / 3.0;
        assert!(mean0.abs() < 1e-6 && (var0 - 1.0).abs() < 1e-5);
        assert_eq!(
            z[0][1], 0.0,
            "a constant column is centred, not divided by zero"
        );
        assert_eq!(s.invert(&z[2]), rows[2]);
    }
}
