//! Named experiments of the Surfaces lab ([`SurfacePreset`]): one choice that expands to a whole
//! comparison — the mesh, the panels (each a flow and its panel-level variant: the Laplacian of
//! MCF, the constraint set of the conformal flow), the steps, the colour and, for the race, the
//! wall-clock budget. The lab (`#/surfaces?preset=figure-2`), the `<decflow-surface preset>`
//! element, the generated TS types and the CLI read the same list (docs/flows.md#flows-figure-2).

use crate::surface::SurfaceFlowKind;
use decflow_conformal::ConstraintSet;
use decflow_core::ChoiceMetadata;
use decflow_dec::generate::examples::SurfaceExample;
use decflow_dec::operators::laplacian::LaplacianKind;
use serde_json::{json, Map, Value};

/// One panel of a preset: a flow and its panel-level variant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PresetPanel {
    pub flow: SurfaceFlowKind,
    /// The Laplacian, for the flows that take one (MCF).
    pub laplacian: Option<LaplacianKind>,
    /// The constraint set, for the conformal flow.
    pub constraints: Option<ConstraintSet>,
}

const fn conformal(c: ConstraintSet) -> PresetPanel {
    PresetPanel { flow: SurfaceFlowKind::Conformal, laplacian: None, constraints: Some(c) }
}

const fn mcf(l: LaplacianKind) -> PresetPanel {
    PresetPanel { flow: SurfaceFlowKind::Mcf, laplacian: Some(l), constraints: None }
}

const fn explicit_mcf(l: LaplacianKind) -> PresetPanel {
    PresetPanel { flow: SurfaceFlowKind::ExplicitMcf, laplacian: Some(l), constraints: None }
}

/// What a [`SurfacePreset`] expands to.
pub struct SurfacePresetSpec {
    /// The built-in example it runs on (at its default resolution).
    pub mesh: SurfaceExample,
    /// The panels, left to right.
    pub panels: &'static [PresetPanel],
    /// The conformal step τ (curvature space), when the preset sets it.
    pub tau: Option<f64>,
    /// The MCF step in units of the Laplacian's time unit, when the preset sets it.
    pub mcf_step: Option<f64>,
    /// The lab's colour choice (a per-vertex field or a texture pattern of the renderer:
    /// `checker`, `grid`).
    pub color: &'static str,
    /// The race's wall-clock budget per panel in seconds (the race mode), or none.
    pub race_seconds: Option<f64>,
}

impl ChoiceMetadata for SurfacePresetSpec {
    fn metadata(&self) -> Map<String, Value> {
        let panels: Vec<Value> = self
            .panels
            .iter()
            .map(|p| {
                let mut o = Map::new();
                o.insert("flow".into(), p.flow.name().into());
                if let Some(l) = p.laplacian {
                    o.insert("laplacian".into(), l.name().into());
                }
                if let Some(c) = p.constraints {
                    o.insert("constraints".into(), c.name().into());
                }
                Value::Object(o)
            })
            .collect();
        let mut step = Map::new();
        if let Some(t) = self.mcf_step {
            step.insert(SurfaceFlowKind::Mcf.name().into(), t.into());
        }
        if let Some(t) = self.tau {
            step.insert(SurfaceFlowKind::Conformal.name().into(), t.into());
        }
        let mut m = Map::new();
        m.insert("mesh".into(), self.mesh.name().into());
        m.insert("panels".into(), Value::Array(panels));
        m.insert("step".into(), Value::Object(step));
        m.insert("color".into(), self.color.into());
        m.insert("race_seconds".into(), self.race_seconds.map_or(Value::Null, |s| json!(s)));
        m
    }
}

decflow_core::named_choice! {
    /// The Surfaces lab's named experiments (the seed's Figures 2 and 3).
    pub enum SurfacePreset: SurfacePresetSpec {
        what = "surface preset", default = Figure2;
        /// Seed Figure 2 on a surface with a handle: with the period conditions the checkerboard
        /// stays conformal; without them it shears (docs/flows.md#flows-figure-2).
        Figure2 { name: "figure-2", label: "Figure 2: conformal flow with and without the handle constraints",
            description: "The bumpy torus under conformal flow, constrained beside no handle constraints, with a checkerboard.",
            spec: SurfacePresetSpec {
                mesh: SurfaceExample::BumpyTorus,
                panels: &[conformal(ConstraintSet::Constrained), conformal(ConstraintSet::NoHandles)],
                tau: Some(0.5), mcf_step: None, color: "checker", race_seconds: None,
            } },
        /// Seed Figure 2's genus-0 counterpart: the {1, N} projection on and off.
        Figure2Genus0 { name: "figure-2-genus-0", label: "Figure 2 on a sphere: with and without the {1, N} projection",
            description: "The bumpy blob under conformal flow, constrained beside no {1, N} projection, with a checkerboard.",
            spec: SurfacePresetSpec {
                mesh: SurfaceExample::BumpyBlobSmall,
                panels: &[conformal(ConstraintSet::Constrained), conformal(ConstraintSet::NoProjection)],
                tau: Some(0.5), mcf_step: None, color: "checker", race_seconds: None,
            } },
        /// Seed Figure 3: the same wall-clock budget for every flow, each at its own largest
        /// stable step (docs/flows.md#flows-race, docs/flows.md#flows-figure-3).
        Figure3 { name: "figure-3", label: "Figure 3: the race, equal wall-clock time per flow",
            description: "Implicit cotan MCF, conformal flow and explicit MCF on the bumpy torus for 10 s each, each at its largest stable step.",
            spec: SurfacePresetSpec {
                mesh: SurfaceExample::BumpyTorus,
                panels: &[mcf(LaplacianKind::Cotan), conformal(ConstraintSet::Constrained), explicit_mcf(LaplacianKind::Cotan)],
                tau: None, mcf_step: None, color: "checker", race_seconds: Some(10.0),
            } },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use decflow_core::choice::entries;

    #[test]
    fn every_preset_names_valid_panels() {
        for &p in SurfacePreset::ALL {
            let s = p.spec();
            assert!(!s.panels.is_empty() && s.panels.len() <= 3, "{}", p.name());
            for panel in s.panels {
                // each panel carries exactly the variant its flow takes
                let takes_laplacian = panel.flow != SurfaceFlowKind::Conformal;
                assert_eq!(panel.laplacian.is_some(), takes_laplacian, "{}", p.name());
                assert_eq!(panel.constraints.is_some(), !takes_laplacian, "{}", p.name());
            }
            assert!(s.tau.map_or(true, |t| t > 0.0 && t < 1.0));
            assert!(s.race_seconds.map_or(true, |t| t > 0.0));
        }
    }

    #[test]
    fn metadata_lists_the_expansion() {
        let v = serde_json::to_value(entries::<SurfacePreset>()).unwrap();
        let f2 = &v["choices"][0];
        assert_eq!(f2["name"], "figure-2");
        assert_eq!(f2["mesh"], "bumpy-torus");
        assert_eq!(f2["color"], "checker");
        assert_eq!(f2["panels"][1]["constraints"], "conformal-no-handles");
        assert_eq!(f2["step"]["conformal"], 0.5);
        assert!(f2["race_seconds"].is_null());
        let f3 = v["choices"].as_array().unwrap().iter().find(|c| c["name"] == "figure-3").unwrap();
        assert_eq!(f3["race_seconds"], 10.0);
        assert_eq!(f3["panels"][0]["laplacian"], "cotan");
        assert_eq!(f3["panels"][2]["flow"], "explicit-mcf");
    }
}
