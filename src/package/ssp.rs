//! The SSP 1.0 systems (`.ssp` archives with `SystemStructure.ssd`, the
//! FMUs under `resources/` and, for the ship system, its parameter values
//! as an `.ssv` file bound to the system):
//!
//! - `StewartSystem.ssp`: BaseMotion (`deck`) + StewartPlatform (`plant`) +
//!   StewartController (`controller`), every start value as shipped.
//! - `StewartShipSystem.ssp`: ShipMotion (`ship`) -> ShipDeck (`deck`) ->
//!   StewartPlatform <-> StewartController with the parameters of
//!   `scenarios/sea_hs1_tp8_scale25.toml` (one source, as for the OSP
//!   structure). Each component binds its own parameter set,
//!   `resources/sea_hs1_tp8_scale25_<component>.ssv`, in its own variable
//!   names and with a parameter connector for each (where libcosim and
//!   Ecos read bindings); the system also binds them all in one set,
//!   `resources/sea_hs1_tp8_scale25.ssv`, named `<component>.<variable>`
//!   (the form fmpy's `simulate_ssp` takes as its `parameter_set`).
//!
//! Connections follow the same-name rule; each component declares every
//! Real output and only the inputs a connection feeds (an unconnected input,
//! p_ref say, keeps its start value: a master that sets every declared input
//! connector, like fmpy's simulate_ssp which starts them at 0, would
//! otherwise overwrite it).

use crate::master::scenario::{Scenario, Value};
use crate::model_info as info;
use crate::package::xml::{element, finish, io_error, XmlResult};
use fmi2_export::description::{Causality, VarType};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The namespace of OSP's SSP annotations.
const OSP_ANNOTATIONS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// One SSP system: its file, name, components (name, model) and default
/// experiment; `scenario` names the scenario whose parameters it binds.
pub struct System {
    pub file: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub components: &'static [(&'static str, &'static str)],
    pub stop_time: f64,
    /// The communication step the system needs (s): the controller's
    /// design step, carried in the DefaultExperiment the OSP way.
    pub step: f64,
    pub scenario: Option<&'static str>,
}

pub const DECK_SYSTEM: System = System {
    file: "StewartSystem.ssp",
    name: "StewartSystem",
    description: "Ship-mounted Stewart platform: deck motion, plant and controller wired by name",
    components: &[
        ("deck", "BaseMotion"),
        ("plant", "StewartPlatform"),
        ("controller", "StewartController"),
    ],
    stop_time: 20.0,
    step: 1e-3,
    scenario: None,
};

pub const SHIP_SYSTEM: System = System {
    file: "StewartShipSystem.ssp",
    name: "StewartShipSystem",
    description: "The platform on a ship: ship motion, deck adapter, plant and controller wired by name, the parameters of scenarios/sea_hs1_tp8_scale25.toml",
    components: &[
        ("ship", "ShipMotion"),
        ("deck", "ShipDeck"),
        ("plant", "StewartPlatform"),
        ("controller", "StewartController"),
    ],
    stop_time: 240.0,
    step: 1e-3,
    scenario: Some("sea_hs1_tp8_scale25"),
};

fn scenario(stem: &str) -> Result<Scenario, String> {
    Scenario::load(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(format!("{stem}.toml")),
    )
}

impl System {
    /// Connections by the same-name rule: every input of one component
    /// that another has as an output, as (from, connector, to).
    pub fn connections(&self) -> Vec<(&'static str, &'static str, &'static str)> {
        let mut out = Vec::new();
        for (to, to_id) in self.components {
            for input in info(to_id)
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
            {
                let from = self.components.iter().find(|(from, id)| {
                    from != to
                        && info(id)
                            .variables
                            .iter()
                            .any(|v| v.name == input.name && v.causality == Causality::Output)
                });
                if let Some((from, _)) = from {
                    out.push((*from, input.name, *to));
                }
            }
        }
        out
    }

    /// The bound parameters, `<component>.<variable>` and value, from the
    /// system's scenario (the platform table expanded).
    pub fn parameters(&self) -> Result<Vec<(String, Value)>, String> {
        let Some(stem) = self.scenario else {
            return Ok(Vec::new());
        };
        let sc = scenario(stem)?;
        let ship = sc
            .ship
            .as_ref()
            .ok_or("the ship system's scenario has no ship")?;
        let mut out = Vec::new();
        for (component, settings) in [
            ("ship", ship.motion.clone()),
            ("deck", ship.deck.clone()),
            ("plant", sc.plant_settings()),
            ("controller", sc.controller_settings()),
        ] {
            out.extend(
                settings
                    .into_iter()
                    .map(|(n, v)| (format!("{component}.{n}"), v)),
            );
        }
        Ok(out)
    }

    fn ssv_name(&self) -> Option<String> {
        self.scenario.map(|s| format!("resources/{s}.ssv"))
    }

    /// The parameter set `component` binds, in its own variable names.
    pub fn component_parameters(&self, component: &str) -> Result<Vec<(String, Value)>, String> {
        let prefix = format!("{component}.");
        Ok(self
            .parameters()?
            .into_iter()
            .filter_map(|(n, v)| n.strip_prefix(&prefix).map(|own| (own.to_string(), v)))
            .collect())
    }

    /// Where `component`'s own parameter set lives in the archive.
    fn component_ssv_name(&self, component: &str) -> Option<String> {
        self.scenario
            .map(|s| format!("resources/{s}_{component}.ssv"))
    }

    /// SystemStructure.ssd.
    pub fn ssd(&self) -> XmlResult<String> {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.write_event(Event::Start(element(
            "ssd:SystemStructureDescription",
            &[
                (
                    "xmlns:ssc",
                    "http://ssp-standard.org/SSP1/SystemStructureCommon",
                ),
                (
                    "xmlns:ssd",
                    "http://ssp-standard.org/SSP1/SystemStructureDescription",
                ),
                // On the root: libcosim's SSP 1.0 reader refuses the archive
                // when the annotation's element declares it.
                ("xmlns:osp", OSP_ANNOTATIONS),
                ("version", "1.0"),
                ("name", self.name),
                ("description", self.description),
            ],
        )))?;
        w.write_event(Event::Start(element("ssd:System", &[("name", self.name)])))?;
        if let Some(source) = self.ssv_name() {
            w.write_event(Event::Start(BytesStart::new("ssd:ParameterBindings")))?;
            w.write_event(Event::Empty(element(
                "ssd:ParameterBinding",
                &[("source", &source)],
            )))?;
            w.write_event(Event::End(BytesEnd::new("ssd:ParameterBindings")))?;
        }
        let connections = self.connections();
        w.write_event(Event::Start(BytesStart::new("ssd:Elements")))?;
        for (name, id) in self.components {
            let bound = self
                .component_parameters(name)
                .map_err(|e| quick_xml::Error::Io(std::sync::Arc::new(std::io::Error::other(e))))?;
            let binding = self.component_ssv_name(name).filter(|_| !bound.is_empty());
            component(&mut w, name, id, &connections, &bound, binding.as_deref())?;
        }
        w.write_event(Event::End(BytesEnd::new("ssd:Elements")))?;
        w.write_event(Event::Start(BytesStart::new("ssd:Connections")))?;
        for (from, c, to) in connections {
            w.write_event(Event::Empty(element(
                "ssd:Connection",
                &[
                    ("startElement", from),
                    ("startConnector", c),
                    ("endElement", to),
                    ("endConnector", c),
                ],
            )))?;
        }
        w.write_event(Event::End(BytesEnd::new("ssd:Connections")))?;
        w.write_event(Event::End(BytesEnd::new("ssd:System")))?;
        let stop = format!("{:?}", self.stop_time);
        w.write_event(Event::Start(element(
            "ssd:DefaultExperiment",
            &[("startTime", "0.0"), ("stopTime", &stop)],
        )))?;
        // SSP 1.0 has no step attribute: the step goes in OSP's annotation,
        // which libcosim's `from_ssp_file` uses when it is given no step.
        w.write_event(Event::Start(BytesStart::new("ssd:Annotations")))?;
        w.write_event(Event::Start(element(
            "ssc:Annotation",
            &[("type", "com.opensimulationplatform")],
        )))?;
        w.write_event(Event::Start(BytesStart::new("osp:Algorithm")))?;
        let step = format!("{:?}", self.step);
        w.write_event(Event::Empty(element(
            "osp:FixedStepAlgorithm",
            &[("baseStepSize", &step)],
        )))?;
        w.write_event(Event::End(BytesEnd::new("osp:Algorithm")))?;
        w.write_event(Event::End(BytesEnd::new("ssc:Annotation")))?;
        w.write_event(Event::End(BytesEnd::new("ssd:Annotations")))?;
        w.write_event(Event::End(BytesEnd::new("ssd:DefaultExperiment")))?;
        w.write_event(Event::End(BytesEnd::new("ssd:SystemStructureDescription")))?;
        Ok(finish(w))
    }

    /// The `.ssv` parameter set of the bound scenario.
    pub fn ssv(&self) -> Result<Option<String>, String> {
        let Some(stem) = self.scenario else {
            return Ok(None);
        };
        let parameters = self.parameters()?;
        parameter_set(stem, &parameters)
            .map(Some)
            .map_err(|e| e.to_string())
    }

    /// The `.ssv` parameter set `component` binds, if it binds any. It is
    /// named after the scenario, as the system's set is: Ecos merges the
    /// components' sets of one name and applies them by that name.
    pub fn component_ssv(&self, component: &str) -> Result<Option<String>, String> {
        let bound = self.component_parameters(component)?;
        match self.scenario {
            Some(stem) if !bound.is_empty() => parameter_set(stem, &bound)
                .map(Some)
                .map_err(|e| e.to_string()),
            _ => Ok(None),
        }
    }

    /// Writes `<out_dir>/<file>`: the SSD, the FMUs (already in `out_dir`)
    /// and the parameter set.
    pub fn write(&self, out_dir: &Path) -> Result<PathBuf, String> {
        let path = out_dir.join(self.file);
        let at = |e: std::io::Error| format!("{}: {e}", path.display());
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).map_err(at)?);
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let mut entry = |name: &str, bytes: &[u8]| -> std::io::Result<()> {
            zip.start_file(name, opts)?;
            zip.write_all(bytes)
        };
        entry(
            "SystemStructure.ssd",
            self.ssd().map_err(io_error).map_err(at)?.as_bytes(),
        )
        .map_err(at)?;
        for (_, id) in self.components {
            let fmu = std::fs::read(out_dir.join(format!("{id}.fmu"))).map_err(at)?;
            entry(&format!("resources/{id}.fmu"), &fmu).map_err(at)?;
        }
        if let (Some(name), Some(ssv)) = (self.ssv_name(), self.ssv()?) {
            entry(&name, ssv.as_bytes()).map_err(at)?;
        }
        for (component, _) in self.components {
            if let (Some(name), Some(set)) = (
                self.component_ssv_name(component),
                self.component_ssv(component)?,
            ) {
                entry(&name, set.as_bytes()).map_err(at)?;
            }
        }
        zip.finish()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    }
}

/// One component with its Real outputs and fed inputs as connectors, a
/// parameter connector for each parameter it binds, and its binding.
fn component(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    id: &str,
    connections: &[(&str, &str, &str)],
    bound: &[(String, Value)],
    binding: Option<&str>,
) -> XmlResult<()> {
    let source = format!("resources/{id}.fmu");
    w.write_event(Event::Start(element(
        "ssd:Component",
        &[
            ("name", name),
            ("type", "application/x-fmu-sharedlibrary"),
            ("source", &source),
        ],
    )))?;
    let fed = |input: &str| {
        connections
            .iter()
            .any(|(_, c, to)| *to == name && *c == input)
    };
    w.write_event(Event::Start(BytesStart::new("ssd:Connectors")))?;
    for v in info(id).variables.iter().filter(|v| {
        v.ty == VarType::Real
            && (v.causality == Causality::Output
                || (v.causality == Causality::Input && fed(v.name)))
    }) {
        let kind = if v.causality == Causality::Input {
            "input"
        } else {
            "output"
        };
        w.write_event(Event::Start(element(
            "ssd:Connector",
            &[("name", v.name), ("kind", kind)],
        )))?;
        w.write_event(Event::Empty(BytesStart::new("ssc:Real")))?;
        w.write_event(Event::End(BytesEnd::new("ssd:Connector")))?;
    }
    for (parameter, value) in bound {
        w.write_event(Event::Start(element(
            "ssd:Connector",
            &[("name", parameter), ("kind", "parameter")],
        )))?;
        let (ty, _) = value.xml();
        w.write_event(Event::Empty(BytesStart::new(format!("ssc:{ty}"))))?;
        w.write_event(Event::End(BytesEnd::new("ssd:Connector")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssd:Connectors")))?;
    if let Some(source) = binding {
        w.write_event(Event::Start(BytesStart::new("ssd:ParameterBindings")))?;
        w.write_event(Event::Empty(element(
            "ssd:ParameterBinding",
            &[("source", source)],
        )))?;
        w.write_event(Event::End(BytesEnd::new("ssd:ParameterBindings")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssd:Component")))?;
    Ok(())
}

/// An SSP 1.0 parameter set (`.ssv`).
fn parameter_set(name: &str, parameters: &[(String, Value)]) -> XmlResult<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.write_event(Event::Start(element(
        "ssv:ParameterSet",
        &[
            (
                "xmlns:ssv",
                "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
            ),
            ("version", "1.0"),
            ("name", name),
        ],
    )))?;
    w.write_event(Event::Start(BytesStart::new("ssv:Parameters")))?;
    for (n, value) in parameters {
        w.write_event(Event::Start(element("ssv:Parameter", &[("name", n)])))?;
        let (ty, text) = value.xml();
        let tag = format!("ssv:{ty}");
        w.write_event(Event::Empty(element(&tag, &[("value", &text)])))?;
        w.write_event(Event::End(BytesEnd::new("ssv:Parameter")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssv:Parameters")))?;
    w.write_event(Event::End(BytesEnd::new("ssv:ParameterSet")))?;
    Ok(finish(w))
}

/// Writes both systems into `out_dir` (the FMUs must be there).
pub fn write_all(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    [DECK_SYSTEM, SHIP_SYSTEM]
        .iter()
        .map(|s| s.write(out_dir))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn connections_in(text: &str) -> usize {
        roxmltree::Document::parse(text)
            .unwrap()
            .descendants()
            .filter(|n| n.tag_name().name() == "Connection")
            .count()
    }

    #[test]
    fn the_deck_system_lists_every_connection() {
        let n = connections_in(&DECK_SYSTEM.ssd().unwrap());
        assert_eq!(n, DECK_SYSTEM.connections().len());
        // legs 6, measurements 13, leg lengths 6, deck to plant 12 and to
        // controller 12 (its pose, and its twist for the feedforward), the
        // legs' rates and forces to the controller 18 (the friction estimate).
        assert_eq!(n, 67);
    }

    /// Both systems carry the step they need in their DefaultExperiment, as
    /// OSP's fixed-step algorithm (SSP 1.0 has no step attribute).
    #[test]
    fn the_default_experiment_carries_the_systems_step() {
        for system in [&DECK_SYSTEM, &SHIP_SYSTEM] {
            let text = system.ssd().unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap();
            let experiment = doc
                .descendants()
                .find(|n| n.tag_name().name() == "DefaultExperiment")
                .unwrap();
            let algorithm = experiment
                .descendants()
                .find(|n| n.tag_name().name() == "FixedStepAlgorithm")
                .unwrap();
            assert_eq!(algorithm.tag_name().namespace(), Some(OSP_ANNOTATIONS));
            assert_eq!(
                doc.root_element().lookup_namespace_uri(Some("osp")),
                Some(OSP_ANNOTATIONS),
                "declared on the root, where libcosim reads it"
            );
            assert_eq!(algorithm.attribute("baseStepSize"), Some("0.001"));
        }
    }

    #[test]
    fn the_ship_system_binds_its_scenario() {
        let text = SHIP_SYSTEM.ssd().unwrap();
        // The deck system's 67, the ship's 18 cog outputs into ShipDeck and
        // the plant's deck wrench (6) back into it.
        assert_eq!(connections_in(&text), 67 + 18 + 6);
        assert!(text.contains("source=\"resources/sea_hs1_tp8_scale25.ssv\""));
        let ssv = SHIP_SYSTEM.ssv().unwrap().unwrap();
        let doc = roxmltree::Document::parse(&ssv).unwrap();
        let value = |name: &str| {
            doc.descendants()
                .find(|n| n.attribute("name") == Some(name))
                .and_then(|n| n.first_element_child())
                .and_then(|n| n.attribute("value"))
                .map(str::to_string)
        };
        assert_eq!(value("ship.hs").as_deref(), Some("1.0"));
        assert_eq!(value("deck.mount_position_body[1]").as_deref(), Some("0.8"));
        assert_eq!(value("controller.mode").as_deref(), Some("0"));
    }

    /// Each component binds its own set, in its own variable names, each a
    /// parameter of its model with a parameter connector; together the sets
    /// are the system's set.
    #[test]
    fn each_component_binds_its_own_parameters_by_its_own_names() {
        let doc_text = SHIP_SYSTEM.ssd().unwrap();
        let doc = roxmltree::Document::parse(&doc_text).unwrap();
        let mut total = 0;
        for (name, id) in SHIP_SYSTEM.components {
            let own = SHIP_SYSTEM.component_parameters(name).unwrap();
            // The scenario keeps the plant's defaults: it binds nothing.
            assert_eq!(own.is_empty(), *name == "plant", "{name}");
            if own.is_empty() {
                continue;
            }
            total += own.len();
            let set = SHIP_SYSTEM.component_ssv(name).unwrap().unwrap();
            let set = roxmltree::Document::parse(&set).unwrap();
            assert_eq!(
                set.root_element().attribute("name"),
                Some("sea_hs1_tp8_scale25"),
                "{name}: Ecos applies the components' sets by the scenario's name"
            );
            let element = doc
                .descendants()
                .find(|n| n.tag_name().name() == "Component" && n.attribute("name") == Some(name))
                .unwrap();
            let source = format!("resources/sea_hs1_tp8_scale25_{name}.ssv");
            assert!(element
                .descendants()
                .any(|n| n.tag_name().name() == "ParameterBinding"
                    && n.attribute("source") == Some(&source)));
            for (parameter, _) in &own {
                let var = info(id)
                    .named(parameter)
                    .unwrap_or_else(|| panic!("{name}: {parameter} is not a variable of {id}"));
                assert_eq!(var.causality, Causality::Parameter, "{name}.{parameter}");
                assert!(element
                    .descendants()
                    .any(|n| n.tag_name().name() == "Connector"
                        && n.attribute("name") == Some(parameter)
                        && n.attribute("kind") == Some("parameter")));
            }
        }
        assert_eq!(total, SHIP_SYSTEM.parameters().unwrap().len());
        let ship = SHIP_SYSTEM.component_parameters("ship").unwrap();
        assert!(ship.iter().any(|(n, v)| n == "hs" && v.xml().1 == "1.0"));
    }
}
