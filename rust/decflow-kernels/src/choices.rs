//! Every named choice of the kernels as one JSON document (`choicesJson()` across the wasm
//! boundary). Each list is `{what, default, choices: [{name, label, description, aliases?, …}]}`
//! with the metadata of its kind (a Laplacian's `time_unit`, an example's `default_resolution`,
//! `vertices` and `size`, a surface flow's `adaptive_default`, a surface preset's expansion, an error code's
//! `retry_smaller_step`). `scripts/build-wasm.mjs` turns it into `web/generated/choices.ts`; the
//! CLI reads it at run time for its help and its option checks.
//!
//! Adding a value to any of these enums adds it here, and so to the CLI, the UI and the TS types.

use crate::presets::SurfacePreset;
use crate::surface::SurfaceFlowKind;
use decflow_conformal::{ConstraintSet, EigenMethod};
use decflow_core::choice::{entries, ChoiceList};
use decflow_core::{ErrorCode, SurfaceField};
use decflow_curves::{CurveFlowKind, CurvePreset};
use decflow_dec::diagnostics::ProblemKind;
use decflow_dec::generate::builtin::BuiltinComplex;
use decflow_dec::generate::examples::SurfaceExample;
use decflow_dec::geometry::DualArea;
use decflow_dec::operators::export::MeshOperator;
use decflow_dec::operators::laplacian::{LaplacianKind, TimeUnit};
use decflow_hodge::lab::CochainOp;
use decflow_hodge::InnerProduct;
use decflow_mcf::Normalization;
use decflow_solve::SolverChoice;
use serde::Serialize;

/// All the named choices (module docs).
#[derive(Clone, Debug, Serialize)]
pub struct Choices {
    pub laplacian: ChoiceList,
    pub time_unit: ChoiceList,
    pub normalization: ChoiceList,
    pub solver: ChoiceList,
    pub eigen_method: ChoiceList,
    pub conformal_constraints: ChoiceList,
    pub dual_area: ChoiceList,
    pub surface_flow: ChoiceList,
    pub surface_field: ChoiceList,
    pub surface_example: ChoiceList,
    pub surface_preset: ChoiceList,
    pub curve_flow: ChoiceList,
    pub curve_preset: ChoiceList,
    pub mesh_operator: ChoiceList,
    pub mesh_problem: ChoiceList,
    pub builtin_complex: ChoiceList,
    pub cochain_operator: ChoiceList,
    pub inner_product: ChoiceList,
    pub error_code: ChoiceList,
}

/// The lists.
pub fn choices() -> Choices {
    Choices {
        laplacian: entries::<LaplacianKind>(),
        time_unit: entries::<TimeUnit>(),
        normalization: entries::<Normalization>(),
        solver: entries::<SolverChoice>(),
        eigen_method: entries::<EigenMethod>(),
        conformal_constraints: entries::<ConstraintSet>(),
        dual_area: entries::<DualArea>(),
        surface_flow: entries::<SurfaceFlowKind>(),
        surface_field: entries::<SurfaceField>(),
        surface_example: entries::<SurfaceExample>(),
        surface_preset: entries::<SurfacePreset>(),
        curve_flow: entries::<CurveFlowKind>(),
        curve_preset: entries::<CurvePreset>(),
        mesh_operator: entries::<MeshOperator>(),
        mesh_problem: entries::<ProblemKind>(),
        builtin_complex: entries::<BuiltinComplex>(),
        cochain_operator: entries::<CochainOp>(),
        inner_product: entries::<InnerProduct>(),
        error_code: entries::<ErrorCode>(),
    }
}

/// [`choices`] as JSON.
pub fn choices_json() -> String {
    serde_json::to_string(&choices()).expect("choices serialise")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_list_has_unique_names_and_its_default() {
        let v: serde_json::Value = serde_json::from_str(&choices_json()).unwrap();
        let lists = v.as_object().unwrap();
        assert_eq!(lists.len(), 19);
        for (key, list) in lists {
            let names: Vec<&str> =
                list["choices"].as_array().unwrap().iter().map(|c| c["name"].as_str().unwrap()).collect();
            let mut sorted = names.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(sorted.len(), names.len(), "{key}: duplicate names");
            assert!(names.contains(&list["default"].as_str().unwrap()), "{key}: default not listed");
            for c in list["choices"].as_array().unwrap() {
                assert!(
                    !c["label"].as_str().unwrap().is_empty() && c["description"].as_str().unwrap().ends_with('.'),
                    "{key}: {c}"
                );
            }
        }
        assert_eq!(v["laplacian"]["choices"][3]["name"], "intrinsic-delaunay");
        assert_eq!(v["laplacian"]["choices"][1]["time_unit"], "dimensionless");
        assert_eq!(v["surface_flow"]["choices"][1]["adaptive_default"], true);
        assert_eq!(v["builtin_complex"]["default"], "torus-7");
        assert_eq!(v["cochain_operator"]["choices"][2]["name"], "star-inv");
        assert_eq!(v["inner_product"]["choices"][2]["name"], "whitney-galerkin");
    }

    #[test]
    fn example_vertex_counts_are_those_of_the_generated_meshes() {
        for &e in SurfaceExample::ALL {
            let s = e.spec();
            if s.shape.vertex_count(s.default_resolution) > 50_000 {
                continue; // the 164k sphere: the formula is checked at lower levels
            }
            assert_eq!(e.generate(None).1.len(), s.shape.vertex_count(s.default_resolution), "{}", e.name());
        }
        let v = serde_json::to_value(entries::<SurfaceExample>()).unwrap();
        let size =
            |name: &str| v["choices"].as_array().unwrap().iter().find(|c| c["name"] == name).unwrap()["size"].clone();
        assert_eq!(size("noisy-torus"), "512 V");
        assert_eq!(size("noisy-sphere"), "2.6k V");
        assert_eq!(size("noisy-sphere-164k"), "164k V");
        assert_eq!(size("bumpy-torus"), "2k V");
    }
}
