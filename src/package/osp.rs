//! OSP files for libcosim and the other OSP-IS masters: an
//! `<model>_OspModelDescription.xml` per FMU (its input and output arrays as
//! variable groups typed by their unit) and an `OspSystemStructure.xml` of a
//! ship-in-the-loop scenario (ShipMotion -> ShipDeck -> StewartPlatform <->
//! StewartController), its initial values taken from the scenario file, its
//! connections those of the same-name groups, written with `quick-xml`.

use crate::master::scenario::{Scenario, Value};
use crate::model_info as info;
use crate::package::xml::{element, finish, text_element, XmlResult};
use fmi2_export::description::{Causality, ModelInfo, VarType};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// One variable group: an input or output array of Reals.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    pub name: &'static str,
    /// The OSP-IS element: LinearDisplacement, AngularVelocity, Force, ... or Generic.
    pub kind: &'static str,
    pub causality: Causality,
    pub variables: Vec<&'static str>,
}

/// The variable group elements this writer uses, in the order OSP-IS
/// 1.0.0's `VariableGroupsType` sequence requires them (its XSD's
/// `xs:sequence`: a document that lists a Force after a LinearVelocity, as
/// these files once did, fails the schema).
pub const SCHEMA_ORDER: [&str; 11] = [
    "Generic",
    "Force",
    "Torque",
    "LinearVelocity",
    "AngularVelocity",
    "LinearDisplacement",
    "AngularDisplacement",
    "LinearAcceleration",
    "AngularAcceleration",
    "LinearMechanicalPort",
    "AngularMechanicalPort",
];

/// `kind`'s place in [`SCHEMA_ORDER`].
fn schema_rank(kind: &str) -> usize {
    SCHEMA_ORDER
        .iter()
        .position(|k| *k == kind)
        .expect("every group kind is in the schema order")
}

/// The OSP-IS type of a 3-vector `name` of `unit` (Generic for anything
/// else). Euler angle rates (`*_rpy_rate`) are in rad/s but are not an
/// angular velocity (they are one only at zero roll and pitch): Generic, so
/// a tool never offers them for an AngularVelocity.
fn kind_of(name: &str, unit: Option<&str>, n: usize) -> &'static str {
    if name.ends_with("rpy_rate") {
        return "Generic";
    }
    match (unit, n) {
        (Some("m"), 3) => "LinearDisplacement",
        (Some("rad"), 3) => "AngularDisplacement",
        (Some("m/s"), 3) => "LinearVelocity",
        (Some("rad/s"), 3) => "AngularVelocity",
        (Some("m/s2"), 3) => "LinearAcceleration",
        (Some("rad/s2"), 3) => "AngularAcceleration",
        (Some("N"), 3) => "Force",
        (Some("N.m"), 3) => "Torque",
        _ => "Generic",
    }
}

/// The input and output arrays of `info`, in modelDescription order.
pub fn groups(info: &'static ModelInfo) -> Vec<Group> {
    let mut out: Vec<Group> = Vec::new();
    for v in info.variables.iter().filter(|v| {
        v.ty == VarType::Real && matches!(v.causality, Causality::Input | Causality::Output)
    }) {
        let Some((base, _)) = v.name.split_once('[') else {
            continue;
        };
        match out.last_mut() {
            Some(g) if g.name == base => g.variables.push(v.name),
            _ => out.push(Group {
                name: base,
                kind: "Generic",
                causality: v.causality,
                variables: vec![v.name],
            }),
        }
    }
    for g in &mut out {
        let unit = info.named(g.variables[0]).and_then(|v| v.unit);
        g.kind = kind_of(g.name, unit, g.variables.len());
    }
    if let Some(pose) = pose_group(&out) {
        out.push(pose);
    }
    out
}

/// The 6-element pose group a ship model's pose also forms,
/// (north, east, down, roll, pitch, yaw): public vessel FMUs publish their
/// pose as one Generic group of six, so ShipMotion offers it as an output
/// and ShipDeck as an input, beside the two typed groups of three.
pub const POSE_GROUP: &str = "cog_pose_ned";

fn pose_group(groups: &[Group]) -> Option<Group> {
    let find = |name: &str| groups.iter().find(|g| g.name == name);
    let (position, angles) = (find("cog_position_ned")?, find("cog_rpy")?);
    (position.causality == angles.causality).then(|| Group {
        name: POSE_GROUP,
        kind: "Generic",
        causality: position.causality,
        variables: position
            .variables
            .iter()
            .chain(&angles.variables)
            .copied()
            .collect(),
    })
}

/// A mechanical port (OSP-IS): a force or torque group with the velocity
/// group it does work on, as (element, member groups (element, group)).
/// Connected port to port, the force runs one way and the velocity the
/// other; libcosim pairs the member groups in order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Port {
    pub name: &'static str,
    pub kind: &'static str,
    pub members: [(&'static str, &'static str); 2],
}

const DECK_PORTS: [Port; 2] = [
    Port {
        name: "deck_linear_port",
        kind: "LinearMechanicalPort",
        members: [("Force", "deck_force"), ("LinearVelocity", "base_v")],
    },
    Port {
        name: "deck_angular_port",
        kind: "AngularMechanicalPort",
        members: [("Torque", "deck_torque"), ("AngularVelocity", "base_w")],
    },
];

const SHIP_DECK_PORTS: [Port; 4] = [
    DECK_PORTS[0],
    DECK_PORTS[1],
    Port {
        name: "cog_linear_port",
        kind: "LinearMechanicalPort",
        members: [
            ("Force", "load_force_body"),
            ("LinearVelocity", "cog_velocity_body"),
        ],
    },
    Port {
        name: "cog_angular_port",
        kind: "AngularMechanicalPort",
        members: [
            ("Torque", "load_moment_body"),
            ("AngularVelocity", "cog_angular_velocity_body"),
        ],
    },
];

/// The mechanical ports of a model: the plant's at the mount (its load on
/// the deck with the deck velocity it sees), ShipDeck's at the mount and at
/// the ship's CoG (the load on the hull with the hull's body velocities),
/// for a ship model with force inputs. ShipMotion prescribes its motion and
/// has none.
pub fn ports(model_identifier: &str) -> &'static [Port] {
    match model_identifier {
        "StewartPlatform" => &DECK_PORTS,
        "ShipDeck" => &SHIP_DECK_PORTS,
        _ => &[],
    }
}

fn write_group(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    kind: &str,
    name: &str,
    g: &Group,
) -> XmlResult<()> {
    w.write_event(Event::Start(element(kind, &[("name", name)])))?;
    for v in &g.variables {
        let unit = info.named(v).and_then(|x| x.unit).unwrap_or("1");
        w.write_event(Event::Empty(element(
            "Variable",
            &[("ref", v), ("unit", unit)],
        )))?;
    }
    w.write_event(Event::End(BytesEnd::new(kind)))?;
    Ok(())
}

/// `<modelName>_OspModelDescription.xml` of one model.
pub fn model_description(info: &'static ModelInfo) -> XmlResult<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("utf-8"), None)))?;
    w.write_event(Event::Start(element(
        "OspModelDescription",
        &[
            (
                "xmlns",
                "https://open-simulation-platform.com/OspModelDescription/1.0.0",
            ),
            ("version", "1.0"),
        ],
    )))?;
    w.write_event(Event::Start(BytesStart::new("VariableGroups")))?;
    let all = groups(info);
    let mut in_order: Vec<&Group> = all.iter().collect();
    in_order.sort_by_key(|g| schema_rank(g.kind));
    for g in in_order {
        write_group(&mut w, info, g.kind, g.name, g)?;
    }
    let mut port_order: Vec<&Port> = ports(info.model_identifier).iter().collect();
    port_order.sort_by_key(|p| schema_rank(p.kind));
    for port in port_order {
        w.write_event(Event::Start(element(port.kind, &[("name", port.name)])))?;
        for (kind, group) in port.members {
            let g = all
                .iter()
                .find(|g| g.name == group)
                .expect("a port's groups exist");
            write_group(&mut w, info, kind, &format!("{}.{group}", port.name), g)?;
        }
        w.write_event(Event::End(BytesEnd::new(port.kind)))?;
    }
    w.write_event(Event::End(BytesEnd::new("VariableGroups")))?;
    w.write_event(Event::End(BytesEnd::new("OspModelDescription")))?;
    Ok(finish(w))
}

/// Simulator names and models of the ship-in-the-loop system.
pub const SIMULATORS: [(&str, &str); 4] = [
    ("ship", "ShipMotion"),
    ("deck", "ShipDeck"),
    ("plant", "StewartPlatform"),
    ("controller", "StewartController"),
];

/// Group connections: first port to port wherever two simulators have the
/// same mechanical port, then by name every input group of one simulator
/// that another has as an output group of the same size and that no
/// connected port carries, as (from, group or port, to).
pub fn group_connections() -> Vec<(&'static str, &'static str, &'static str)> {
    let mut out = Vec::new();
    let mut carried: Vec<(&str, &str)> = Vec::new();
    for (i, (a, a_id)) in SIMULATORS.iter().enumerate() {
        for (b, b_id) in &SIMULATORS[i + 1..] {
            for port in ports(a_id) {
                if ports(b_id).iter().any(|p| p.name == port.name) {
                    out.push((*a, port.name, *b));
                    for (_, group) in port.members {
                        carried.extend([(*a, group), (*b, group)]);
                    }
                }
            }
        }
    }
    for (to, to_id) in SIMULATORS {
        // The pose group repeats the two typed pose groups: never both.
        for input in groups(info(to_id))
            .into_iter()
            .filter(|g| g.causality == Causality::Input && g.name != POSE_GROUP)
        {
            let from = SIMULATORS.iter().find(|(from, id)| {
                *from != to
                    && groups(info(id)).iter().any(|g| {
                        g.name == input.name
                            && g.causality == Causality::Output
                            && g.variables.len() == input.variables.len()
                    })
            });
            if let Some((from, _)) = from {
                if !carried.contains(&(to, input.name)) {
                    out.push((*from, input.name, to));
                }
            }
        }
    }
    out
}

fn initial_values(w: &mut Writer<Vec<u8>>, settings: &[(String, Value)]) -> XmlResult<()> {
    if settings.is_empty() {
        return Ok(());
    }
    w.write_event(Event::Start(BytesStart::new("InitialValues")))?;
    for (name, value) in settings {
        w.write_event(Event::Start(element("InitialValue", &[("variable", name)])))?;
        let (tag, text) = value.xml();
        w.write_event(Event::Empty(element(tag, &[("value", &text)])))?;
        w.write_event(Event::End(BytesEnd::new("InitialValue")))?;
    }
    w.write_event(Event::End(BytesEnd::new("InitialValues")))?;
    Ok(())
}

/// `OspSystemStructure.xml` of the ship-in-the-loop scenario `sc`.
pub fn system_structure(sc: &Scenario) -> Result<String, String> {
    let ship = sc
        .ship
        .as_ref()
        .ok_or("an OSP system structure needs a scenario with a ship")?;
    write_structure(sc, ship).map_err(|e| e.to_string())
}

fn write_structure(sc: &Scenario, ship: &crate::master::scenario::Ship) -> XmlResult<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("utf-8"), None)))?;
    w.write_event(Event::Start(element(
        "OspSystemStructure",
        &[
            (
                "xmlns",
                "http://opensimulationplatform.com/MSMI/OSPSystemStructure",
            ),
            ("version", "0.1"),
        ],
    )))?;
    text_element(&mut w, "StartTime", &[], "0.0")?;
    text_element(&mut w, "BaseStepSize", &[], &format!("{:?}", sc.step))?;
    text_element(&mut w, "Algorithm", &[], "fixedStep")?;
    w.write_event(Event::Start(BytesStart::new("Simulators")))?;
    for (name, id) in SIMULATORS {
        let source = format!("{id}.fmu");
        let settings: Vec<(String, Value)> = match name {
            "ship" => ship.motion.clone(),
            "deck" => ship.deck.clone(),
            "plant" => sc.plant_settings(),
            _ => sc.controller_settings(),
        };
        let el = element("Simulator", &[("name", name), ("source", &source)]);
        if settings.is_empty() {
            w.write_event(Event::Empty(el))?;
            continue;
        }
        w.write_event(Event::Start(el))?;
        initial_values(&mut w, &settings)?;
        w.write_event(Event::End(BytesEnd::new("Simulator")))?;
    }
    w.write_event(Event::End(BytesEnd::new("Simulators")))?;
    w.write_event(Event::Start(BytesStart::new("Connections")))?;
    for (from, group, to) in group_connections() {
        w.write_event(Event::Start(BytesStart::new("VariableGroupConnection")))?;
        for sim in [from, to] {
            w.write_event(Event::Empty(element(
                "VariableGroup",
                &[("simulator", sim), ("name", group)],
            )))?;
        }
        w.write_event(Event::End(BytesEnd::new("VariableGroupConnection")))?;
    }
    w.write_event(Event::End(BytesEnd::new("Connections")))?;
    w.write_event(Event::End(BytesEnd::new("OspSystemStructure")))?;
    Ok(finish(w))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ShipMotion's pose is also one Generic group of six, as public vessel
    /// FMUs publish theirs, and ShipDeck takes it: north, east, down, roll,
    /// pitch, yaw; the structure connects the typed groups, not both.
    #[test]
    fn the_pose_is_offered_as_one_generic_group_of_six_too() {
        for (info, causality) in [
            (&crate::ship_motion::INFO, Causality::Output),
            (&crate::ship_deck::INFO, Causality::Input),
        ] {
            let all = groups(info);
            let pose = all.iter().find(|g| g.name == POSE_GROUP).unwrap();
            assert_eq!((pose.kind, pose.causality), ("Generic", causality));
            assert_eq!(
                pose.variables,
                [
                    "cog_position_ned[1]",
                    "cog_position_ned[2]",
                    "cog_position_ned[3]",
                    "cog_rpy[1]",
                    "cog_rpy[2]",
                    "cog_rpy[3]"
                ]
            );
        }
        assert!(!group_connections().iter().any(|(_, g, _)| *g == POSE_GROUP));
        assert!(groups(&crate::stewart_platform::INFO)
            .iter()
            .all(|g| g.name != POSE_GROUP));
    }

    #[test]
    fn groups_are_typed_by_unit_and_connect_the_whole_chain() {
        let ship = groups(&crate::ship_motion::INFO);
        let pos = ship.iter().find(|g| g.name == "cog_position_ned").unwrap();
        assert_eq!((pos.kind, pos.variables.len()), ("LinearDisplacement", 3));
        let c = group_connections();
        for (from, group, to) in [
            ("ship", "cog_angular_velocity_body", "deck"),
            ("deck", "deck_linear_port", "plant"),
            ("deck", "deck_angular_port", "plant"),
            ("deck", "base_rpy", "controller"),
            ("plant", "q", "controller"),
            ("controller", "leg_force", "plant"),
        ] {
            assert!(
                c.contains(&(from, group, to)),
                "{from}.{group} -> {to} in {c:?}"
            );
        }
        // 23 in all (docs/cosimulation.md): ship to deck 6, deck to plant 4, deck to
        // controller 4, plant to controller 8, controller to plant 1.
        let between = |a: &str, b: &str| c.iter().filter(|(x, _, y)| *x == a && *y == b).count();
        assert_eq!(
            [
                between("ship", "deck"),
                between("deck", "plant"),
                between("deck", "controller"),
                between("plant", "controller"),
                between("controller", "plant"),
            ],
            [6, 4, 4, 8, 1]
        );
        assert_eq!(c.len(), 23);
        // Every input array of the deck, the plant and the controller is fed.
        for (name, id) in &SIMULATORS[1..] {
            for g in groups(info(id))
                .iter()
                .filter(|g| g.causality == Causality::Input)
            {
                let by_port = ports(id).iter().any(|p| {
                    p.members.iter().any(|(_, m)| *m == g.name)
                        && c.iter()
                            .any(|(a, port, b)| *port == p.name && (a == name || b == name))
                });
                let fed = by_port
                    || c.iter()
                        .any(|(_, group, to)| to == name && *group == g.name);
                // The pose group repeats two fed groups.
                let optional =
                    g.name.ends_with("_ref") || g.name.ends_with("_ext") || g.name == POSE_GROUP;
                assert!(fed || optional, "{name}.{} is not fed", g.name);
            }
        }
    }

    /// Every model description lists its groups in the order the OSP-IS
    /// 1.0.0 schema's sequence requires, each typed group holds at most
    /// the schema's three variables, each port holds its force (torque)
    /// group before its velocity group, and Euler rates are Generic.
    #[test]
    fn model_descriptions_follow_the_schemas_sequence() {
        for model in crate::MODELS {
            let text = model_description(model).unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap();
            let groups = doc
                .descendants()
                .find(|n| n.tag_name().name() == "VariableGroups")
                .unwrap();
            let ranks: Vec<usize> = groups
                .children()
                .filter(|n| n.is_element())
                .map(|n| schema_rank(n.tag_name().name()))
                .collect();
            assert!(
                ranks.windows(2).all(|w| w[0] <= w[1]),
                "{}: {ranks:?}",
                model.model_identifier
            );
            for g in groups.descendants().filter(|n| {
                n.is_element()
                    && !["Generic", "VariableGroups", "Variable"].contains(&n.tag_name().name())
            }) {
                let children: Vec<&str> = g
                    .children()
                    .filter(|n| n.is_element())
                    .map(|n| n.tag_name().name())
                    .collect();
                match g.tag_name().name() {
                    "LinearMechanicalPort" => assert_eq!(children, ["Force", "LinearVelocity"]),
                    "AngularMechanicalPort" => assert_eq!(children, ["Torque", "AngularVelocity"]),
                    _ => assert!(children.len() <= 3 && children.iter().all(|c| *c == "Variable")),
                }
            }
        }
        let deck = groups(&crate::ship_deck::INFO);
        let rates = deck.iter().find(|g| g.name == "base_rpy_rate").unwrap();
        assert_eq!(rates.kind, "Generic");
        let w = deck.iter().find(|g| g.name == "base_w").unwrap();
        assert_eq!(w.kind, "AngularVelocity");
    }

    #[test]
    fn the_files_are_well_formed() {
        for info in crate::MODELS {
            roxmltree::Document::parse(&model_description(info).unwrap()).unwrap();
        }
        let sc = Scenario::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("scenarios/sea_hs1_tp8_scale25.toml"),
        )
        .unwrap();
        let text = system_structure(&sc).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let hs = doc
            .descendants()
            .find(|n| n.attribute("variable") == Some("hs"))
            .unwrap();
        assert_eq!(
            hs.first_element_child().unwrap().attribute("value"),
            Some("1.0")
        );
    }
}
