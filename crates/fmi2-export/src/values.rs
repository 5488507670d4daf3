//! Storage of every variable's current value, indexed by value reference.

use crate::description::{Boolean, Integer, ModelInfo, Real, RealArray, Text, VarType};
use nalgebra::{SVector, Vector3};

#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub text: Vec<String>,
}

impl Values {
    /// All variables at their start values (0 where the XML gives none).
    pub fn from_start(info: &ModelInfo) -> Self {
        let mut v = Self {
            real: vec![0.0; info.n_real],
            integer: vec![0; info.n_integer],
            boolean: vec![false; info.n_boolean],
            text: vec![String::new(); info.n_string],
        };
        for var in info.variables {
            let s = var.start.unwrap_or(0.0);
            let i = var.vr as usize;
            match var.ty {
                VarType::Real => v.real[i] = s,
                VarType::Integer => v.integer[i] = s as i32,
                VarType::Boolean => v.boolean[i] = s != 0.0,
                VarType::String => v.text[i] = var.start_text.unwrap_or_default().to_string(),
            }
        }
        v
    }

    pub fn real(&self, r: Real) -> f64 {
        self.real[r.0 as usize]
    }

    pub fn set_real(&mut self, r: Real, x: f64) {
        self.real[r.0 as usize] = x;
    }

    pub fn array<const N: usize>(&self, a: RealArray<N>) -> SVector<f64, N> {
        let s = a.0 as usize;
        SVector::from_column_slice(&self.real[s..s + N])
    }

    pub fn vec3(&self, a: RealArray<3>) -> Vector3<f64> {
        self.array(a)
    }

    pub fn set_array<const N: usize>(&mut self, a: RealArray<N>, x: &SVector<f64, N>) {
        let s = a.0 as usize;
        self.real[s..s + N].copy_from_slice(x.as_slice());
    }

    pub fn integer(&self, i: Integer) -> i32 {
        self.integer[i.0 as usize]
    }

    pub fn set_integer(&mut self, i: Integer, x: i32) {
        self.integer[i.0 as usize] = x;
    }

    pub fn boolean(&self, b: Boolean) -> bool {
        self.boolean[b.0 as usize]
    }

    pub fn text(&self, t: Text) -> &str {
        &self.text[t.0 as usize]
    }
}
