//! The URDF reader: links (inertials, visuals, collisions), joints and RotorS' motor-model
//! plugins (`<gazebo><plugin filename="librotors_gazebo_motor_model.so">`), read from the XML
//! tree as written, each with its line; [`super::build`] turns them into a [`super::Vehicle`].
//!
//! The XML is read by roxmltree with no DTD (so no entity expansion: an entity bomb is refused
//! before anything is expanded), at most [`MAX_BYTES`] of text and [`MAX_NODES`] nodes. xacro
//! is not read (it needs ROS's macro processor): a file that uses it is refused with the
//! one-line expansion. Mesh paths are resolved against the vehicle's folder, never through
//! ROS ([`resolve_mesh`]).

use crate::frames::{Mat3, Pose, Vec3, rot_x, rot_y, rot_z};
use crate::input::InputError;
use roxmltree::{Document, Node, ParsingOptions};
use std::path::{Component, Path, PathBuf};

/// The largest URDF read, bytes (16 MiB).
pub const MAX_BYTES: usize = 16 << 20;
/// The most XML nodes read.
pub const MAX_NODES: u32 = 2_000_000;
/// The most links (and joints) a vehicle has.
pub const MAX_LINKS: usize = 1_000;

/// A URDF `<inertial>`.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfInertial {
    /// `<origin>`: the centre of mass and the inertia's axes in the link frame.
    pub origin: Pose,
    /// Whether the `<origin>` was written.
    pub origin_given: bool,
    /// `<mass value>`, kg.
    pub mass_kg: f64,
    /// `<inertia>` about the centre of mass in the origin's axes, kg m^2.
    pub inertia_kg_m2: Mat3,
    /// Its line.
    pub line: usize,
}

/// A visual or collision shape.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// `<box size>`, m.
    Box {
        /// Edge lengths.
        size_m: Vec3,
    },
    /// `<cylinder radius length>` along z.
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Length, m.
        length_m: f64,
    },
    /// `<sphere radius>`.
    Sphere {
        /// Radius, m.
        radius_m: f64,
    },
    /// `<capsule radius length>` along z (the cylinder's length, the caps beyond it).
    Capsule {
        /// Radius, m.
        radius_m: f64,
        /// Length of the cylinder part, m.
        length_m: f64,
    },
    /// `<mesh filename scale>`.
    Mesh {
        /// The file name as written.
        filename: String,
        /// Its scale along x, y, z.
        scale: Vec3,
    },
}

/// A `<visual>` or `<collision>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// Its pose in the link frame.
    pub origin: Pose,
    /// What it is.
    pub geometry: Geometry,
    /// The material's colour (RGBA in 0..1), when one is given here or by name.
    pub rgba: Option<[f64; 4]>,
    /// Its line.
    pub line: usize,
}

/// A URDF `<link>`.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfLink {
    /// `name`.
    pub name: String,
    /// Its line.
    pub line: usize,
    /// `<inertial>`, when given.
    pub inertial: Option<UrdfInertial>,
    /// `<visual>`s.
    pub visuals: Vec<Shape>,
    /// `<collision>`s.
    pub collisions: Vec<Shape>,
}

/// A URDF joint's `type`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UrdfJointType {
    /// `fixed`.
    Fixed,
    /// `revolute`.
    Revolute,
    /// `continuous`.
    Continuous,
    /// `prismatic`.
    Prismatic,
}

/// A URDF `<limit>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UrdfLimit {
    /// `lower`, rad or m.
    pub lower: f64,
    /// `upper`, rad or m.
    pub upper: f64,
    /// `effort`, N m or N.
    pub effort: f64,
    /// `velocity`, rad/s or m/s.
    pub velocity: f64,
}

/// A URDF `<joint>`.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfJoint {
    /// `name`.
    pub name: String,
    /// Its line.
    pub line: usize,
    /// `type`.
    pub kind: UrdfJointType,
    /// `<parent link>`.
    pub parent: String,
    /// `<child link>`.
    pub child: String,
    /// `<origin>`: the child frame in the parent frame at zero position.
    pub origin: Pose,
    /// `<axis xyz>` as written (default 1 0 0), not yet normalized.
    pub axis: Vec3,
    /// `<limit>`, when given.
    pub limit: Option<UrdfLimit>,
    /// `<dynamics damping>`.
    pub damping: f64,
    /// `<dynamics friction>`.
    pub friction: f64,
}

/// A RotorS motor-model plugin's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorPlugin {
    /// Its line.
    pub line: usize,
    /// `jointName`.
    pub joint: String,
    /// `linkName`, when given.
    pub link: Option<String>,
    /// `turningDirection` is `ccw`.
    pub ccw: bool,
    /// `motorConstant`, N s^2.
    pub motor_constant: f64,
    /// `momentConstant`, m.
    pub moment_constant: f64,
    /// `maxRotVelocity`, rad/s.
    pub max_rot_velocity: f64,
    /// `timeConstantUp`, s (RotorS' default 1/80 s).
    pub time_constant_up: f64,
    /// `timeConstantDown`, s (RotorS' default 1/40 s).
    pub time_constant_down: f64,
    /// `rotorDragCoefficient`.
    pub rotor_drag_coefficient: f64,
    /// `rollingMomentCoefficient`.
    pub rolling_moment_coefficient: f64,
    /// `motorNumber`, when given.
    pub motor_number: Option<u32>,
}

/// A URDF file as written.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfRobot {
    /// `<robot name>`.
    pub name: String,
    /// Its links.
    pub links: Vec<UrdfLink>,
    /// Its joints.
    pub joints: Vec<UrdfJoint>,
    /// Its motor-model plugins.
    pub rotors: Vec<RotorPlugin>,
}

/// Named materials' colours (`<robot><material name>`).
type Materials = Vec<(String, Option<[f64; 4]>)>;

/// Errors of one file: a closure that names the line of a node.
struct Ctx<'a> {
    doc: &'a Document<'a>,
    file: Option<&'a Path>,
}

impl Ctx<'_> {
    fn line(&self, n: Node) -> usize {
        self.doc.text_pos_at(n.range().start).row as usize
    }

    fn err(&self, n: Node, field: impl Into<String>, message: impl Into<String>) -> InputError {
        InputError {
            file: self.file.map(Path::to_path_buf),
            line: Some(self.line(n)),
            field: Some(field.into()),
            message: message.into(),
        }
    }

    fn attr<'b>(&self, n: Node<'b, 'b>, name: &str, what: &str) -> Result<&'b str, InputError> {
        n.attribute(name).ok_or_else(|| {
            self.err(
                n,
                what,
                format!("<{}> needs the attribute `{name}`", n.tag_name().name()),
            )
        })
    }

    fn number(&self, n: Node, text: &str, what: &str) -> Result<f64, InputError> {
        let v: f64 = text
            .trim()
            .parse()
            .map_err(|_| self.err(n, what, format!("`{}` is not a number", text.trim())))?;
        if !v.is_finite() {
            return Err(self.err(n, what, format!("{v} is not a finite number")));
        }
        Ok(v)
    }

    fn numbers<const N: usize>(
        &self,
        n: Node,
        text: &str,
        what: &str,
    ) -> Result<[f64; N], InputError> {
        let parts: Vec<&str> = text.split_whitespace().collect();
        if parts.len() != N {
            return Err(self.err(
                n,
                what,
                format!("`{}` needs {N} numbers, has {}", text.trim(), parts.len()),
            ));
        }
        let mut out = [0.0; N];
        for (o, p) in out.iter_mut().zip(parts) {
            *o = self.number(n, p, what)?;
        }
        Ok(out)
    }

    fn origin(&self, parent: Node, what: &str) -> Result<(Pose, bool), InputError> {
        let Some(o) = child(parent, "origin") else {
            return Ok((Pose::identity(), false));
        };
        let xyz = match o.attribute("xyz") {
            Some(t) => self.numbers::<3>(o, t, &format!("{what} <origin xyz>"))?,
            None => [0.0; 3],
        };
        let rpy = match o.attribute("rpy") {
            Some(t) => self.numbers::<3>(o, t, &format!("{what} <origin rpy>"))?,
            None => [0.0; 3],
        };
        Ok((
            Pose::new(rotation_rpy(rpy), Vec3::new(xyz[0], xyz[1], xyz[2])),
            true,
        ))
    }
}

/// URDF's fixed-axis roll, pitch, yaw: `Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rotation_rpy([roll, pitch, yaw]: [f64; 3]) -> Mat3 {
    rot_z(yaw) * rot_y(pitch) * rot_x(roll)
}

fn child<'a, 'b>(n: Node<'a, 'b>, tag: &str) -> Option<Node<'a, 'b>> {
    n.children().find(|c| c.is_element() && c.has_tag_name(tag))
}

fn children<'a, 'b>(n: Node<'a, 'b>, tag: &'static str) -> impl Iterator<Item = Node<'a, 'b>> {
    n.children()
        .filter(move |c| c.is_element() && c.has_tag_name(tag))
}

/// What a file error says when nothing is located.
fn file_error(file: Option<&Path>, line: Option<usize>, message: String) -> InputError {
    InputError {
        file: file.map(Path::to_path_buf),
        line,
        field: None,
        message,
    }
}

/// Reads a URDF's text (`file` names it in errors).
pub fn parse(text: &str, file: Option<&Path>) -> Result<UrdfRobot, InputError> {
    if text.len() > MAX_BYTES {
        return Err(file_error(
            file,
            None,
            format!(
                "the URDF is {} bytes; QMS reads at most {} MiB (meshes belong in their own files)",
                text.len(),
                MAX_BYTES >> 20
            ),
        ));
    }
    if text.contains("xmlns:xacro") || text.contains("<xacro:") {
        return Err(file_error(
            file,
            text.find("xacro")
                .map(|o| crate::input::line_of_offset(text, o)),
            format!(
                "this is a xacro file, which QMS does not expand (it needs ROS's macro processor); expand it first with the `xacro` Python package, which runs without ROS: pip install xacro && xacro {} > vehicle.urdf",
                file.map(|f| f.display().to_string())
                    .unwrap_or_else(|| "FILE.urdf.xacro".into())
            ),
        ));
    }
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        let message = match e {
            roxmltree::Error::DtdDetected => "the file has a document type declaration (<!DOCTYPE>), which URDF does not use and QMS does not read (its entities could expand without bound)".to_string(),
            roxmltree::Error::NodesLimitReached => format!("more than {MAX_NODES} XML nodes"),
            other => format!("not well-formed XML: {other}"),
        };
        file_error(file, Some(pos.row as usize), message)
    })?;
    let ctx = Ctx { doc: &doc, file };
    let root = doc.root_element();
    if !root.has_tag_name("robot") {
        return Err(ctx.err(
            root,
            "robot",
            format!(
                "a URDF's root element is <robot>, this one's is <{}>",
                root.tag_name().name()
            ),
        ));
    }
    let name = root.attribute("name").unwrap_or("robot").to_string();
    let mut links = Vec::new();
    let mut joints = Vec::new();
    let mut rotors = Vec::new();
    let materials = named_materials(&ctx, root)?;
    for n in root.children().filter(Node::is_element) {
        match n.tag_name().name() {
            "link" => {
                if links.len() >= MAX_LINKS {
                    return Err(ctx.err(
                        n,
                        "link",
                        format!("more than {MAX_LINKS} links: QMS simulates vehicles of at most {MAX_LINKS} links"),
                    ));
                }
                links.push(read_link(&ctx, n, &materials)?);
            }
            "joint" => {
                if joints.len() >= MAX_LINKS {
                    return Err(ctx.err(
                        n,
                        "joint",
                        format!("more than {MAX_LINKS} joints: QMS simulates vehicles of at most {MAX_LINKS} links"),
                    ));
                }
                joints.push(read_joint(&ctx, n)?);
            }
            "gazebo" => {
                for p in children(n, "plugin") {
                    let is_motor = p
                        .attribute("filename")
                        .is_some_and(|f| f.contains("motor_model"));
                    if is_motor {
                        rotors.push(read_plugin(&ctx, p)?);
                    }
                }
            }
            _ => {}
        }
    }
    Ok(UrdfRobot {
        name,
        links,
        joints,
        rotors,
    })
}

fn named_materials(ctx: &Ctx, root: Node) -> Result<Materials, InputError> {
    let mut out = Vec::new();
    for m in children(root, "material") {
        if let Some(name) = m.attribute("name") {
            out.push((name.to_string(), material_rgba(ctx, m, &[])?));
        }
    }
    Ok(out)
}

fn material_rgba(
    ctx: &Ctx,
    m: Node,
    named: &[(String, Option<[f64; 4]>)],
) -> Result<Option<[f64; 4]>, InputError> {
    if let Some(c) = child(m, "color") {
        let rgba = ctx.numbers::<4>(c, ctx.attr(c, "rgba", "material <color>")?, "<color rgba>")?;
        return Ok(Some(rgba));
    }
    Ok(m.attribute("name")
        .and_then(|name| named.iter().find(|(n, _)| n == name))
        .and_then(|(_, c)| *c))
}

fn read_link(
    ctx: &Ctx,
    n: Node,
    materials: &[(String, Option<[f64; 4]>)],
) -> Result<UrdfLink, InputError> {
    let name = ctx.attr(n, "name", "link")?.to_string();
    let what = format!("link \"{name}\"");
    let inertial = match child(n, "inertial") {
        None => None,
        Some(i) => {
            let (origin, origin_given) = ctx.origin(i, &format!("{what} <inertial>"))?;
            let mass_kg = match child(i, "mass") {
                Some(m) => ctx.number(
                    m,
                    ctx.attr(m, "value", &format!("{what} <mass>"))?,
                    &format!("{what} <mass value>"),
                )?,
                None => {
                    return Err(ctx.err(i, format!("{what} <inertial>"), "needs a <mass value>"));
                }
            };
            let inertia_kg_m2 = match child(i, "inertia") {
                Some(t) => {
                    let mut v = [0.0; 6];
                    for (k, key) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
                        .iter()
                        .enumerate()
                    {
                        v[k] = match t.attribute(*key) {
                            Some(s) => ctx.number(t, s, &format!("{what} <inertia {key}>"))?,
                            None => 0.0,
                        };
                    }
                    let [ixx, ixy, ixz, iyy, iyz, izz] = v;
                    Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz)
                }
                None => Mat3::zeros(),
            };
            Some(UrdfInertial {
                origin,
                origin_given,
                mass_kg,
                inertia_kg_m2,
                line: ctx.line(i),
            })
        }
    };
    let mut visuals = Vec::new();
    for v in children(n, "visual") {
        if let Some(s) = read_shape(ctx, v, &format!("{what} <visual>"), materials)? {
            visuals.push(s);
        }
    }
    let mut collisions = Vec::new();
    for v in children(n, "collision") {
        if let Some(s) = read_shape(ctx, v, &format!("{what} <collision>"), materials)? {
            collisions.push(s);
        }
    }
    Ok(UrdfLink {
        name,
        line: ctx.line(n),
        inertial,
        visuals,
        collisions,
    })
}

fn positive(ctx: &Ctx, n: Node, key: &str, what: &str) -> Result<f64, InputError> {
    let v = ctx.number(n, ctx.attr(n, key, what)?, &format!("{what} {key}"))?;
    if !(v > 0.0) {
        return Err(ctx.err(n, format!("{what} {key}"), format!("{v} must be above 0")));
    }
    Ok(v)
}

fn read_shape(
    ctx: &Ctx,
    v: Node,
    what: &str,
    materials: &[(String, Option<[f64; 4]>)],
) -> Result<Option<Shape>, InputError> {
    let (origin, _) = ctx.origin(v, what)?;
    let Some(g) = child(v, "geometry") else {
        return Err(ctx.err(v, what, "needs a <geometry>"));
    };
    let Some(shape) = g.children().find(Node::is_element) else {
        return Err(ctx.err(g, what, "<geometry> is empty"));
    };
    let geometry = match shape.tag_name().name() {
        "box" => {
            let s = ctx.numbers::<3>(
                shape,
                ctx.attr(shape, "size", what)?,
                &format!("{what} <box size>"),
            )?;
            if s.iter().any(|x| !(*x > 0.0)) {
                return Err(ctx.err(shape, format!("{what} <box size>"), "sizes must be above 0"));
            }
            Geometry::Box {
                size_m: Vec3::new(s[0], s[1], s[2]),
            }
        }
        "cylinder" => Geometry::Cylinder {
            radius_m: positive(ctx, shape, "radius", what)?,
            length_m: positive(ctx, shape, "length", what)?,
        },
        "capsule" => Geometry::Capsule {
            radius_m: positive(ctx, shape, "radius", what)?,
            length_m: positive(ctx, shape, "length", what)?,
        },
        "sphere" => Geometry::Sphere {
            radius_m: positive(ctx, shape, "radius", what)?,
        },
        "mesh" => {
            let scale = match shape.attribute("scale") {
                Some(t) => {
                    let s = ctx.numbers::<3>(shape, t, &format!("{what} <mesh scale>"))?;
                    Vec3::new(s[0], s[1], s[2])
                }
                None => Vec3::new(1.0, 1.0, 1.0),
            };
            Geometry::Mesh {
                filename: ctx.attr(shape, "filename", what)?.to_string(),
                scale,
            }
        }
        other => {
            return Err(ctx.err(
                shape,
                what,
                format!("<{other}> is not a URDF geometry (box, cylinder, sphere, capsule, mesh)"),
            ));
        }
    };
    let rgba = match child(v, "material") {
        Some(m) => material_rgba(ctx, m, materials)?,
        None => None,
    };
    Ok(Some(Shape {
        origin,
        geometry,
        rgba,
        line: ctx.line(v),
    }))
}

fn read_joint(ctx: &Ctx, n: Node) -> Result<UrdfJoint, InputError> {
    let name = ctx.attr(n, "name", "joint")?.to_string();
    let what = format!("joint \"{name}\"");
    let kind = match ctx.attr(n, "type", &what)? {
        "fixed" => UrdfJointType::Fixed,
        "revolute" => UrdfJointType::Revolute,
        "continuous" => UrdfJointType::Continuous,
        "prismatic" => UrdfJointType::Prismatic,
        other @ ("floating" | "planar") => {
            return Err(ctx.err(
                n,
                format!("{what} type"),
                format!("a `{other}` joint is not supported: the base floats already, and the arm's joints are revolute, continuous, prismatic or fixed"),
            ));
        }
        other => {
            return Err(ctx.err(
                n,
                format!("{what} type"),
                format!(
                    "`{other}` is not a URDF joint type (revolute, continuous, prismatic, fixed)"
                ),
            ));
        }
    };
    let link_of = |tag: &str| -> Result<String, InputError> {
        let c = child(n, tag).ok_or_else(|| ctx.err(n, &what, format!("needs a <{tag} link>")))?;
        Ok(ctx.attr(c, "link", &format!("{what} <{tag}>"))?.to_string())
    };
    let parent = link_of("parent")?;
    let child_link = link_of("child")?;
    let (origin, _) = ctx.origin(n, &what)?;
    let axis = match child(n, "axis") {
        Some(a) => {
            let v = ctx.numbers::<3>(
                a,
                ctx.attr(a, "xyz", &format!("{what} <axis>"))?,
                &format!("{what} <axis xyz>"),
            )?;
            let v = Vec3::new(v[0], v[1], v[2]);
            if kind != UrdfJointType::Fixed && !(v.norm() > 1e-9) {
                return Err(ctx.err(
                    a,
                    format!("{what} <axis xyz>"),
                    "the axis has zero length: give a direction (it is normalized)",
                ));
            }
            v
        }
        None => Vec3::new(1.0, 0.0, 0.0),
    };
    let limit = match child(n, "limit") {
        None => None,
        Some(l) => {
            let get = |key: &str, default: f64| -> Result<f64, InputError> {
                match l.attribute(key) {
                    Some(t) => ctx.number(l, t, &format!("{what} <limit {key}>")),
                    None => Ok(default),
                }
            };
            let limit = UrdfLimit {
                lower: get("lower", 0.0)?,
                upper: get("upper", 0.0)?,
                effort: get("effort", f64::INFINITY)?,
                velocity: get("velocity", f64::INFINITY)?,
            };
            if kind != UrdfJointType::Continuous && limit.lower > limit.upper {
                return Err(ctx.err(
                    l,
                    format!("{what} <limit>"),
                    format!("lower ({}) is above upper ({})", limit.lower, limit.upper),
                ));
            }
            if limit.effort < 0.0 || limit.velocity < 0.0 {
                return Err(ctx.err(
                    l,
                    format!("{what} <limit>"),
                    "effort and velocity are magnitudes: 0 or above",
                ));
            }
            Some(limit)
        }
    };
    let (damping, friction) = match child(n, "dynamics") {
        None => (0.0, 0.0),
        Some(d) => {
            let get = |key: &str| -> Result<f64, InputError> {
                let v = match d.attribute(key) {
                    Some(t) => ctx.number(d, t, &format!("{what} <dynamics {key}>"))?,
                    None => 0.0,
                };
                if v < 0.0 {
                    return Err(ctx.err(
                        d,
                        format!("{what} <dynamics {key}>"),
                        format!("{v} is below 0"),
                    ));
                }
                Ok(v)
            };
            (get("damping")?, get("friction")?)
        }
    };
    Ok(UrdfJoint {
        name,
        line: ctx.line(n),
        kind,
        parent,
        child: child_link,
        origin,
        axis,
        limit,
        damping,
        friction,
    })
}

fn read_plugin(ctx: &Ctx, p: Node) -> Result<RotorPlugin, InputError> {
    let what = format!(
        "motor plugin \"{}\"",
        p.attribute("name").unwrap_or("(unnamed)")
    );
    let text = |tag: &str| child(p, tag).map(|c| (c, c.text().unwrap_or("").trim().to_string()));
    let required = |tag: &str| text(tag).ok_or_else(|| ctx.err(p, &what, format!("needs <{tag}>")));
    let number = |tag: &str, default: Option<f64>| -> Result<f64, InputError> {
        match (text(tag), default) {
            (Some((c, t)), _) => {
                let v = ctx.number(c, &t, &format!("{what} <{tag}>"))?;
                if v < 0.0 {
                    return Err(ctx.err(c, format!("{what} <{tag}>"), format!("{v} is below 0")));
                }
                Ok(v)
            }
            (None, Some(d)) => Ok(d),
            (None, None) => Err(ctx.err(p, &what, format!("needs <{tag}>"))),
        }
    };
    let (dir_node, dir) = required("turningDirection")?;
    let ccw = match dir.as_str() {
        "ccw" => true,
        "cw" => false,
        other => {
            return Err(ctx.err(
                dir_node,
                format!("{what} <turningDirection>"),
                format!("`{other}` is neither `cw` nor `ccw`"),
            ));
        }
    };
    let motor_number = match text("motorNumber") {
        None => None,
        Some((c, t)) => Some(t.parse::<u32>().map_err(|_| {
            ctx.err(
                c,
                format!("{what} <motorNumber>"),
                format!("`{t}` is not a whole number 0 or above"),
            )
        })?),
    };
    Ok(RotorPlugin {
        line: ctx.line(p),
        joint: required("jointName")?.1,
        link: text("linkName").map(|(_, t)| t),
        ccw,
        motor_constant: number("motorConstant", None)?,
        moment_constant: number("momentConstant", None)?,
        max_rot_velocity: number("maxRotVelocity", None)?,
        time_constant_up: number("timeConstantUp", Some(1.0 / 80.0))?,
        time_constant_down: number("timeConstantDown", Some(1.0 / 40.0))?,
        rotor_drag_coefficient: number("rotorDragCoefficient", Some(0.0))?,
        rolling_moment_coefficient: number("rollingMomentCoefficient", Some(0.0))?,
        motor_number,
    })
}

/// A mesh's file from its URDF `filename`, resolved against the vehicle's folder, never through
/// ROS: `package://NAME/REST` is `FOLDER/REST` when that exists, else `FOLDER/NAME/REST`;
/// `file://PATH` and a plain path are relative to the folder. A path that leaves the folder
/// (`..` above it, or absolute) is refused.
pub fn resolve_mesh(folder: &Path, filename: &str) -> Result<PathBuf, String> {
    let (package, rest) = if let Some(r) = filename.strip_prefix("package://") {
        match r.split_once('/') {
            Some((p, rest)) => (Some(p), rest),
            None => return Err(format!("`{filename}` names a package but no file in it")),
        }
    } else if let Some(r) = filename.strip_prefix("file://") {
        (None, r)
    } else {
        (None, filename)
    };
    let inside = |rel: &str| -> Result<PathBuf, String> {
        let p = Path::new(rel);
        let mut depth = 0i32;
        for c in p.components() {
            match c {
                Component::Normal(_) => depth += 1,
                Component::CurDir => {}
                Component::ParentDir => {
                    depth -= 1;
                    if depth < 0 {
                        return Err(format!(
                            "the mesh `{filename}` leaves the vehicle's folder: meshes are read from inside it only"
                        ));
                    }
                }
                Component::RootDir | Component::Prefix(_) => {
                    return Err(format!(
                        "the mesh `{filename}` is an absolute path: meshes are read from inside the vehicle's folder only (write it relative to the URDF)"
                    ));
                }
            }
        }
        Ok(folder.join(p))
    };
    let direct = inside(rest)?;
    match package {
        Some(name) if !direct.exists() => inside(&format!("{name}/{rest}")),
        _ => Ok(direct),
    }
}
