//! The network: a plain multilayer perceptron in burn, initialised from our own seeded
//! generator (ChaCha8) so that one seed gives the same weights on every machine and in every
//! thread, whatever else is drawing random numbers.

use burn::module::{Module, Param};
use burn::nn::Linear;
use burn::tensor::{activation, Device, Tensor, TensorData};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    Relu,
    #[default]
    Gelu,
    Silu,
    Tanh,
}

impl Activation {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "relu" => Some(Activation::Relu),
            "gelu" => Some(Activation::Gelu),
            "silu" => Some(Activation::Silu),
            "tanh" => Some(Activation::Tanh),
            _ => None,
        }
    }
    fn apply(self, x: Tensor<2>) -> Tensor<2> {
        match self {
            Activation::Relu => activation::relu(x),
            Activation::Gelu => activation::gelu(x),
            Activation::Silu => activation::silu(x),
            Activation::Tanh => tanh_by_sigmoid(x),
        }
    }
}

/// `tanh(x) = 2 sigmoid(2x) - 1`, equal within f32 rounding (absolute error ~1e-7). The
/// candidate search runs ~10^7 activations per query, and burn's `tanh` (libm's `tanhf`, ~17 ns
/// an element here, evaluated again in the backward pass with four more passes for `1 - tanh^2`)
/// took 60% of it; `sigmoid` is one `expf` (~4 ns) with a fused backward, so the search is about
/// twice as fast with the same network.
fn tanh_by_sigmoid(x: Tensor<2>) -> Tensor<2> {
    activation::sigmoid(x.mul_scalar(2.0))
        .mul_scalar(2.0)
        .sub_scalar(1.0)
}

/// Depth, width and activation of an MLP.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct MlpConfig {
    pub inputs: usize,
    pub outputs: usize,
    /// Widths of the hidden layers; their count is the depth.
    pub hidden: Vec<usize>,
    pub activation: Activation,
}

#[derive(Module, Debug)]
pub struct Mlp {
    layers: Vec<Linear>,
    #[module(skip)]
    activation: Activation,
}

impl MlpConfig {
    /// Weights uniform in `+-sqrt(6 / fan_in)` (He) for the rectifier-like activations and
    /// `+-sqrt(6 / (fan_in + fan_out))` (Glorot) for tanh and the linear output layer; biases 0.
    pub fn init(&self, seed: u64, device: &Device) -> Mlp {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut widths = vec![self.inputs];
        widths.extend(&self.hidden);
        widths.push(self.outputs);
        let last = widths.len() - 2;
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(k, w)| {
                let (fan_in, fan_out) = (w[0], w[1]);
                let glorot = k == last || self.activation == Activation::Tanh;
                let bound = if glorot {
                    (6.0 / (fan_in + fan_out) as f64).sqrt()
                } else {
                    (6.0 / fan_in as f64).sqrt()
                } as f32;
                let weights: Vec<f32> = (0..fan_in * fan_out)
                    .map(|_| rng.random_range(-bound..bound))
                    .collect();
                Linear {
                    weight: Param::from_tensor(Tensor::from_data(
                        TensorData::new(weights, [fan_in, fan_out]),
                        device,
                    )),
                    bias: Some(Param::from_tensor(Tensor::from_data(
                        TensorData::new(vec![0.0f32; fan_out], [fan_out]),
                        device,
                    ))),
                }
            })
            .collect();
        Mlp {
            layers,
            activation: self.activation,
        }
    }
}

impl Mlp {
    /// `[batch, inputs] -> [batch, outputs]`; the activation follows every layer but the last.
    pub fn forward(&self, x: Tensor<2>) -> Tensor<2> {
        let n = self.layers.len();
        let mut x = x;
        for (k, layer) in self.layers.iter().enumerate() {
            x = layer.forward(x);
            if k + 1 < n {
                x = self.activation.apply(x);
            }
        }
        x
    }

    /// Every weight and bias, flattened in layer order (for tests of determinism).
    pub fn flat_parameters(&self) -> Vec<f32> {
        let mut out = Vec::new();
        for l in &self.layers {
            out.extend(l.weight.val().into_data().iter::<f32>());
            if let Some(b) = &l.bias {
                out.extend(b.val().into_data().iter::<f32>());
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points() -> Vec<f32> {
        (0..=2000).map(|i| -10.0 + 0.01 * i as f32).collect()
    }

    #[test]
    fn tanh_by_sigmoid_is_tanh_and_its_gradient_within_f32_rounding() {
        let x = points();
        let device = Device::flex().autodiff();
        let xt = Tensor::<2>::from_data(TensorData::new(x.clone(), [x.len(), 1]), &device)
            .require_grad();
        let y = tanh_by_sigmoid(xt.clone());
        let grads = y.clone().sum().backward();
        let y: Vec<f32> = y.into_data().iter::<f32>().collect();
        let g: Vec<f32> = xt
            .grad(&grads)
            .expect("a gradient")
            .into_data()
            .iter::<f32>()
            .collect();
        for ((x, y), g) in x.iter().zip(&y).zip(&g) {
            let exact = (*x as f64).tanh();
            assert!(
                (*y as f64 - exact).abs() <= 2.5e-7,
                "tanh({x}) = {y}, not {exact}"
            );
            let slope = 1.0 - exact * exact;
            assert!(
                (*g as f64 - slope).abs() <= 5e-7,
                "tanh'({x}) = {g}, not {slope}"
            );
        }
    }
}
