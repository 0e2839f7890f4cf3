//! From a URDF as written (and a vehicle file's additions) to a [`Vehicle`]: the tree checked
//! (one root, every parent a link, no cycle, no link with two parents), walked depth first from
//! the root with the children in the order their joints are written (Pinocchio's order: the
//! order of `q`), fixed and rotor links merged into the body they hang from, the inertias
//! checked, the rotors and the end effector placed, and what was assumed said as warnings.

use super::file::VehicleFile;
use super::urdf::{self, UrdfJointType, UrdfRobot};
use super::{Body, EndEffector, Frame, JointKind, JointLimits, Rotor, SpinDirection, Vehicle};
use crate::frames::{Mat3, Pose, Vec3};
use crate::input::InputError;
use crate::spatial::Inertia;
use std::collections::HashMap;
use std::path::Path;

/// Where the vehicle's files are, for errors and mesh paths.
#[derive(Clone, Copy, Debug)]
pub struct Origin<'a> {
    /// The URDF's path, named in errors.
    pub urdf_file: Option<&'a Path>,
    /// The vehicle file's path, named in its errors.
    pub vehicle_file: Option<&'a Path>,
    /// The folder meshes are resolved in (`None`: meshes not checked, as for a built-in).
    pub folder: Option<&'a Path>,
}

fn urdf_err(o: &Origin, line: Option<usize>, field: String, message: String) -> InputError {
    InputError {
        file: o.urdf_file.map(Path::to_path_buf),
        line,
        field: Some(field),
        message,
    }
}

fn file_err(o: &Origin, text: Option<&str>, field: String, message: String) -> InputError {
    let line = text.and_then(|t| crate::input::line_of_key_path(t, &field));
    InputError {
        file: o.vehicle_file.map(Path::to_path_buf),
        line,
        field: Some(field),
        message,
    }
}

/// Checks an inertia: mass 0 or above, a tensor whose principal moments are 0 or above (an
/// error otherwise); `Ok(Some(..))` when they break the triangle inequality, which no real body
/// does but real URDFs do (RotorS' Firefly among them): a warning, as Pinocchio takes them.
fn check_inertia(mass_kg: f64, i: &Mat3) -> Result<Option<String>, String> {
    if !(mass_kg >= 0.0) {
        return Err(format!("the mass {mass_kg} kg is below 0"));
    }
    let eig = i.symmetric_eigenvalues();
    let scale = eig.iter().fold(0.0f64, |a, e| a.max(e.abs())).max(1e-300);
    let tol = 1e-9 * scale;
    if eig.iter().any(|e| *e < -tol) {
        return Err(format!(
            "the inertia is not positive semi-definite (principal moments {:.4e}, {:.4e}, {:.4e} kg m^2)",
            eig[0], eig[1], eig[2]
        ));
    }
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    if a + b < c - tol || a + c < b - tol || b + c < a - tol {
        return Ok(Some(format!(
            "its principal moments {a:.4e}, {b:.4e}, {c:.4e} kg m^2 break the triangle inequality (no rigid body has them; simulated as given)"
        )));
    }
    Ok(None)
}

/// Builds the vehicle from a URDF (and a vehicle file, with its text for error lines).
pub fn build(
    robot: &UrdfRobot,
    spec: Option<(&VehicleFile, &str)>,
    origin: Origin,
) -> Result<Vehicle, InputError> {
    let mut warnings = Vec::new();
    let o = &origin;
    // Links and joints by name.
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(urdf_err(
                o,
                Some(l.line),
                format!("link \"{}\"", l.name),
                "two links have this name".into(),
            ));
        }
    }
    if robot.links.is_empty() {
        return Err(urdf_err(
            o,
            None,
            "robot".into(),
            "the URDF has no <link>".into(),
        ));
    }
    let mut joint_names: HashMap<&str, usize> = HashMap::new();
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    for (j, joint) in robot.joints.iter().enumerate() {
        let what = format!("joint \"{}\"", joint.name);
        if joint_names.insert(joint.name.as_str(), j).is_some() {
            return Err(urdf_err(
                o,
                Some(joint.line),
                what,
                "two joints have this name".into(),
            ));
        }
        let Some(&p) = link_index.get(joint.parent.as_str()) else {
            return Err(urdf_err(
                o,
                Some(joint.line),
                format!("{what} <parent>"),
                format!(
                    "its parent link \"{}\" is not a link of this URDF",
                    joint.parent
                ),
            ));
        };
        let Some(&c) = link_index.get(joint.child.as_str()) else {
            return Err(urdf_err(
                o,
                Some(joint.line),
                format!("{what} <child>"),
                format!(
                    "its child link \"{}\" is not a link of this URDF",
                    joint.child
                ),
            ));
        };
        if let Some(other) = parent_joint[c] {
            return Err(urdf_err(
                o,
                Some(joint.line),
                format!("{what} <child>"),
                format!(
                    "link \"{}\" already has a parent joint, \"{}\": a link has one parent (a URDF is a tree)",
                    joint.child, robot.joints[other].name
                ),
            ));
        }
        parent_joint[c] = Some(j);
        child_joints[p].push(j);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    let root = match roots.as_slice() {
        [] => {
            return Err(urdf_err(
                o,
                None,
                "robot".into(),
                "every link has a parent joint, so the joints make a cycle and there is no root link".into(),
            ));
        }
        [r] => *r,
        many => {
            let names: Vec<String> = many
                .iter()
                .take(4)
                .map(|&l| format!("\"{}\" (line {})", robot.links[l].name, robot.links[l].line))
                .collect();
            return Err(urdf_err(
                o,
                Some(robot.links[many[1]].line),
                "robot".into(),
                format!(
                    "{} links have no parent joint ({}): a vehicle is one tree with one root, the base",
                    many.len(),
                    names.join(", ")
                ),
            ));
        }
    };
    let (file, file_text) = match spec {
        Some((f, t)) => (Some(f), Some(t)),
        None => (None, None),
    };
    if let Some(base) = file.and_then(|f| f.base_link.as_deref())
        && base != robot.links[root].name
    {
        return Err(file_err(
            o,
            file_text,
            "base_link".into(),
            format!(
                "\"{base}\" is not the URDF's root link (\"{}\"): the base is the root",
                robot.links[root].name
            ),
        ));
    }
    // Rotor joints: named by the plugins (unless the vehicle file gives the rotors).
    let file_rotors = file.is_some_and(|f| !f.rotors.is_empty());
    let mut rotor_joint: HashMap<usize, usize> = HashMap::new();
    for (k, p) in robot.rotors.iter().enumerate() {
        let Some(&j) = joint_names.get(p.joint.as_str()) else {
            return Err(urdf_err(
                o,
                Some(p.line),
                "motor plugin <jointName>".into(),
                format!(
                    "names the joint \"{}\", which is not a joint of this URDF",
                    p.joint
                ),
            ));
        };
        if let Some(link) = &p.link
            && *link != robot.joints[j].child
        {
            return Err(urdf_err(
                o,
                Some(p.line),
                "motor plugin <linkName>".into(),
                format!(
                    "names the link \"{link}\", but joint \"{}\" moves \"{}\"",
                    p.joint, robot.joints[j].child
                ),
            ));
        }
        if rotor_joint.insert(j, k).is_some() {
            return Err(urdf_err(
                o,
                Some(p.line),
                "motor plugin <jointName>".into(),
                format!("two motor plugins name the joint \"{}\"", p.joint),
            ));
        }
    }
    if file_rotors && !robot.rotors.is_empty() {
        warnings.push(format!(
            "the vehicle file's {} rotors replace the URDF's {} motor plugins (their joints are still welded)",
            file.map_or(0, |f| f.rotors.len()),
            robot.rotors.len()
        ));
    }
    // Link inertias in their link frames.
    let mut link_inertia = Vec::with_capacity(robot.links.len());
    for l in &robot.links {
        let inertia = match &l.inertial {
            None => Inertia::zero(),
            Some(i) => {
                match check_inertia(i.mass_kg, &i.inertia_kg_m2) {
                    Err(msg) => {
                        return Err(urdf_err(
                            o,
                            Some(i.line),
                            format!("link \"{}\" <inertial>", l.name),
                            msg,
                        ));
                    }
                    Ok(Some(w)) => warnings.push(format!("link \"{}\": {w}", l.name)),
                    Ok(None) => {}
                }
                if !i.origin_given && i.mass_kg > 0.0 {
                    warnings.push(format!(
                        "link \"{}\": its <inertial> has no <origin>, so its centre of mass is taken at the link's origin",
                        l.name
                    ));
                }
                let r = i.origin.rotation;
                Inertia::from_com(
                    i.mass_kg,
                    &i.origin.translation,
                    &(r * i.inertia_kg_m2 * r.transpose()),
                )
            }
        };
        link_inertia.push(inertia);
    }
    // Depth first from the root, children in the order their joints are written.
    let mut bodies: Vec<Body> = vec![Body::base(&robot.links[root].name, link_inertia[root])];
    let mut frames: Vec<Frame> = vec![Frame {
        name: robot.links[root].name.clone(),
        body: 0,
        body_from_frame: Pose::identity(),
    }];
    // (link, its frame's index), visited so far.
    let mut frame_of_link: Vec<Option<usize>> = vec![None; robot.links.len()];
    frame_of_link[root] = Some(0);
    let mut depth: Vec<(usize, usize)> = vec![(0, 0)];
    let mut stack: Vec<usize> = child_joints[root].iter().rev().copied().collect();
    let mut moving_joint_names = Vec::new();
    while let Some(j) = stack.pop() {
        let joint = &robot.joints[j];
        let p = link_index[joint.parent.as_str()];
        let c = link_index[joint.child.as_str()];
        let pf = frame_of_link[p].expect("a parent is visited before its children");
        let parent_frame = frames[pf].clone();
        let (pd_moving, pd_all) = depth[pf];
        let on_parent = parent_frame.body_from_frame.compose(&joint.origin);
        let welded = joint.kind == UrdfJointType::Fixed || rotor_joint.contains_key(&j);
        let frame = if welded {
            // Merged into the parent's body.
            let x = crate::spatial::Xform::from_parent_pose(
                &on_parent.rotation,
                &on_parent.translation,
            );
            let b = &mut bodies[parent_frame.body];
            b.inertia = b.inertia + x.transpose_inertia(&link_inertia[c]);
            depth.push((pd_moving, pd_all + 1));
            Frame {
                name: joint.child.clone(),
                body: parent_frame.body,
                body_from_frame: on_parent,
            }
        } else {
            let kind = match joint.kind {
                UrdfJointType::Revolute => JointKind::Revolute,
                UrdfJointType::Continuous => JointKind::Continuous,
                UrdfJointType::Prismatic => JointKind::Prismatic,
                UrdfJointType::Fixed => unreachable!("welded above"),
            };
            if kind == JointKind::Continuous && !file_rotors {
                warnings.push(format!(
                    "joint \"{}\" is continuous and no motor plugin names it: it is an arm joint without position limits (a rotor needs its RotorS plugin or a [[rotors]] entry)",
                    joint.name
                ));
            }
            let mut limits = JointLimits::none();
            match joint.limit {
                Some(l) => {
                    if kind != JointKind::Continuous {
                        limits.lower = l.lower;
                        limits.upper = l.upper;
                    }
                    limits.effort = l.effort;
                    limits.velocity = l.velocity;
                }
                None if kind != JointKind::Continuous => warnings.push(format!(
                    "joint \"{}\" has no <limit>: no position, effort or speed limit",
                    joint.name
                )),
                None => {}
            }
            limits.damping = joint.damping;
            limits.friction = joint.friction;
            bodies.push(Body {
                link: joint.child.clone(),
                joint: joint.name.clone(),
                parent: parent_frame.body,
                parent_from_joint: on_parent,
                kind,
                axis: joint.axis.normalize(),
                limits,
                rest: default_rest(&limits),
                inertia: link_inertia[c],
            });
            moving_joint_names.push(joint.name.clone());
            depth.push((pd_moving + 1, pd_all + 1));
            Frame {
                name: joint.child.clone(),
                body: bodies.len() - 1,
                body_from_frame: Pose::identity(),
            }
        };
        frames.push(frame);
        frame_of_link[c] = Some(frames.len() - 1);
        stack.extend(child_joints[c].iter().rev().copied());
    }
    if let Some(l) = frame_of_link.iter().position(Option::is_none) {
        return Err(urdf_err(
            o,
            Some(robot.links[l].line),
            format!("link \"{}\"", robot.links[l].name),
            "it is not reached from the root link: its joints make a cycle".into(),
        ));
    }
    // Zero-mass bodies that carry others.
    for (b, body) in bodies.iter().enumerate().skip(1) {
        let has_children = bodies.iter().any(|c| c.parent == b);
        if body.inertia.m == 0.0 && has_children {
            warnings.push(format!(
                "link \"{}\" has no mass and carries other links (a frame of the chain, as URDFs often have)",
                body.link
            ));
        }
    }
    // Joint overrides.
    if let Some(f) = file {
        for (k, js) in f.joints.iter().enumerate() {
            let field = |name: &str| format!("joints[{k}].{name}");
            let Some(b) = bodies.iter_mut().skip(1).find(|b| b.joint == js.name) else {
                return Err(file_err(
                    o,
                    file_text,
                    field("name"),
                    format!(
                        "\"{}\" is not one of the arm's joints ({})",
                        js.name,
                        moving_joint_names.join(", ")
                    ),
                ));
            };
            for (v, name) in [
                (js.lower, "lower"),
                (js.upper, "upper"),
                (js.effort, "effort"),
                (js.velocity, "velocity"),
                (js.damping, "damping"),
                (js.friction, "friction"),
            ] {
                if let Some(v) = v
                    && (v.is_nan() || (name != "lower" && name != "upper" && v < 0.0))
                {
                    return Err(file_err(
                        o,
                        file_text,
                        field(name),
                        format!("{v} is not allowed (a magnitude, 0 or above)"),
                    ));
                }
            }
            let l = &mut b.limits;
            l.lower = js.lower.unwrap_or(l.lower);
            l.upper = js.upper.unwrap_or(l.upper);
            l.effort = js.effort.unwrap_or(l.effort);
            l.velocity = js.velocity.unwrap_or(l.velocity);
            l.damping = js.damping.unwrap_or(l.damping);
            l.friction = js.friction.unwrap_or(l.friction);
            if l.lower > l.upper {
                return Err(file_err(
                    o,
                    file_text,
                    field("lower"),
                    format!("lower ({}) is above upper ({})", l.lower, l.upper),
                ));
            }
            let limits = *l;
            b.rest = match js.rest {
                Some(r) if !(limits.lower <= r && r <= limits.upper) => {
                    return Err(file_err(
                        o,
                        file_text,
                        field("rest"),
                        format!(
                            "{r} is outside the joint's range [{}, {}]",
                            limits.lower, limits.upper
                        ),
                    ));
                }
                Some(r) => r,
                None => default_rest(&limits),
            };
        }
    }
    // Rotors.
    let mut rotors = Vec::new();
    if file_rotors {
        let f = file.expect("file_rotors");
        for (k, r) in f.rotors.iter().enumerate() {
            let field = |name: &str| format!("rotors[{k}].{name}");
            let frame = match &r.link {
                None => frames[0].clone(),
                Some(name) => match frames.iter().find(|fr| fr.name == *name) {
                    Some(fr) => fr.clone(),
                    None => {
                        return Err(file_err(
                            o,
                            file_text,
                            field("link"),
                            format!("\"{name}\" is not a link of the URDF"),
                        ));
                    }
                },
            };
            if frame.body != 0 {
                return Err(file_err(
                    o,
                    file_text,
                    field("link"),
                    format!(
                        "\"{}\" moves with the arm: QMS puts rotors on the base (or links fixed to it) only",
                        frame.name
                    ),
                ));
            }
            let axis = Vec3::from(r.axis.unwrap_or([0.0, 0.0, 1.0]));
            if !(axis.norm() > 1e-9) || axis.iter().any(|x| !x.is_finite()) {
                return Err(file_err(
                    o,
                    file_text,
                    field("axis"),
                    "the axis has zero length (or is not finite): give a direction".into(),
                ));
            }
            let position = Vec3::from(r.position_m);
            if position.iter().any(|x| !x.is_finite()) {
                return Err(file_err(
                    o,
                    file_text,
                    field("position_m"),
                    "not finite".into(),
                ));
            }
            let direction = match r.direction.as_str() {
                "ccw" => SpinDirection::Ccw,
                "cw" => SpinDirection::Cw,
                other => {
                    return Err(file_err(
                        o,
                        file_text,
                        field("direction"),
                        format!("\"{other}\" is neither \"ccw\" nor \"cw\""),
                    ));
                }
            };
            let km = match (r.moment_coefficient_n_m_s2, r.moment_constant_m) {
                (Some(km), None) => km,
                (None, Some(c)) => c * r.thrust_coefficient_n_s2,
                _ => {
                    return Err(file_err(o, file_text, field("moment_coefficient_n_m_s2"), "give exactly one of moment_coefficient_n_m_s2 (N m s^2) and moment_constant_m (RotorS' momentConstant, m)".into()));
                }
            };
            let rotor = Rotor {
                name: r.name.clone(),
                position_m: frame.body_from_frame.transform_point(&position),
                axis: (frame.body_from_frame.rotation * axis).normalize(),
                direction,
                thrust_coefficient_n_s2: r.thrust_coefficient_n_s2,
                moment_coefficient_n_m_s2: km,
                max_speed_rad_s: r.max_speed_rad_s,
                time_constant_up_s: r.time_constant_up_s.unwrap_or(1.0 / 80.0),
                time_constant_down_s: r.time_constant_down_s.unwrap_or(1.0 / 40.0),
                inertia_kg_m2: r.inertia_kg_m2.unwrap_or(0.0),
                rotor_drag_coefficient: 0.0,
                rolling_moment_coefficient: 0.0,
            };
            check_rotor(&rotor).map_err(|(name, msg)| file_err(o, file_text, field(name), msg))?;
            rotors.push(rotor);
        }
    } else {
        let mut order: Vec<usize> = (0..robot.rotors.len()).collect();
        order.sort_by_key(|&k| robot.rotors[k].motor_number.unwrap_or(u32::MAX));
        for k in order {
            let p = &robot.rotors[k];
            let j = joint_names[p.joint.as_str()];
            let joint = &robot.joints[j];
            let c = link_index[joint.child.as_str()];
            let frame = &frames[frame_of_link[c].expect("visited")];
            if frame.body != 0 {
                return Err(urdf_err(o, Some(p.line), format!("motor plugin for joint \"{}\"", p.joint), "its rotor moves with the arm: QMS puts rotors on the base (or links fixed to it) only".into()));
            }
            let axis_local = joint.axis.normalize();
            let axis = (frame.body_from_frame.rotation * axis_local).normalize();
            // The rotor's inertia about its axis, through its centre of mass.
            let inertia_kg_m2 = robot.links[c].inertial.as_ref().map_or(0.0, |i| {
                let r = i.origin.rotation;
                let ic = r * i.inertia_kg_m2 * r.transpose();
                axis_local.dot(&(ic * axis_local))
            });
            let rotor = Rotor {
                name: p.joint.clone(),
                position_m: frame.body_from_frame.translation,
                axis,
                direction: if p.ccw {
                    SpinDirection::Ccw
                } else {
                    SpinDirection::Cw
                },
                thrust_coefficient_n_s2: p.motor_constant,
                moment_coefficient_n_m_s2: p.moment_constant * p.motor_constant,
                max_speed_rad_s: p.max_rot_velocity,
                time_constant_up_s: p.time_constant_up,
                time_constant_down_s: p.time_constant_down,
                inertia_kg_m2,
                rotor_drag_coefficient: p.rotor_drag_coefficient,
                rolling_moment_coefficient: p.rolling_moment_coefficient,
            };
            check_rotor(&rotor).map_err(|(name, msg)| {
                urdf_err(
                    o,
                    Some(p.line),
                    format!("motor plugin for joint \"{}\" {name}", p.joint),
                    msg,
                )
            })?;
            rotors.push(rotor);
        }
    }
    if !(3..=12).contains(&rotors.len()) {
        let line = robot.rotors.first().map(|p| p.line);
        return Err(urdf_err(
            o,
            line,
            "rotors".into(),
            format!(
                "a vehicle has 3 to 12 rotors (RotorS motor plugins in the URDF, or [[rotors]] in a vehicle file); this one has {}",
                rotors.len()
            ),
        ));
    }
    // End effector.
    let end_effector = match file.and_then(|f| f.end_effector.as_ref()) {
        Some(ee) => {
            let Some(fr) = frames.iter().find(|f| f.name == ee.link) else {
                return Err(file_err(
                    o,
                    file_text,
                    "end_effector.link".into(),
                    format!("\"{}\" is not a link of the URDF", ee.link),
                ));
            };
            let offset = Vec3::from(ee.offset_m);
            if offset.iter().any(|x| !x.is_finite()) {
                return Err(file_err(
                    o,
                    file_text,
                    "end_effector.offset_m".into(),
                    "not finite".into(),
                ));
            }
            EndEffector {
                link: ee.link.clone(),
                body: fr.body,
                body_from_ee: fr
                    .body_from_frame
                    .compose(&Pose::new(Mat3::identity(), offset)),
            }
        }
        None => {
            // The deepest link: most moving joints from the base, then most joints, then the
            // last written.
            let mut best = 0;
            for (k, d) in depth.iter().enumerate() {
                let is_rotor_link = robot.rotors.iter().any(|p| {
                    joint_names
                        .get(p.joint.as_str())
                        .is_some_and(|&j| robot.joints[j].child == frames[k].name)
                });
                if !is_rotor_link && *d >= depth[best] {
                    best = k;
                }
            }
            let fr = &frames[best];
            warnings.push(format!(
                "end effector: the origin of link \"{}\", the deepest link of the arm (a vehicle file's [end_effector] chooses another)",
                fr.name
            ));
            EndEffector {
                link: fr.name.clone(),
                body: fr.body,
                body_from_ee: fr.body_from_frame,
            }
        }
    };
    let gravity_m_s2 = file.and_then(|f| f.gravity_m_s2).unwrap_or(9.81);
    if !(0.0..100.0).contains(&gravity_m_s2) {
        return Err(file_err(
            o,
            file_text,
            "gravity_m_s2".into(),
            format!("{gravity_m_s2} is outside [0, 100) m/s^2"),
        ));
    }
    let body_drag_n_s2_m2 = match file.and_then(|f| f.drag.as_ref()) {
        Some(d) => {
            if d.body_drag_coefficients_n_s2_m2
                .iter()
                .any(|x| !(*x >= 0.0) || !x.is_finite())
            {
                return Err(file_err(
                    o,
                    file_text,
                    "drag.body_drag_coefficients_n_s2_m2".into(),
                    "drag coefficients are finite, 0 or above".into(),
                ));
            }
            if let Some(c) = d.rotor_drag_coefficient_n_s_m {
                if !(c >= 0.0) || !c.is_finite() {
                    return Err(file_err(
                        o,
                        file_text,
                        "drag.rotor_drag_coefficient_n_s_m".into(),
                        "a drag coefficient is finite, 0 or above".into(),
                    ));
                }
                for r in &mut rotors {
                    r.rotor_drag_coefficient = c;
                }
            }
            Vec3::from(d.body_drag_coefficients_n_s2_m2)
        }
        None => Vec3::zeros(),
    };
    // Meshes: inside the folder, and there.
    if let Some(folder) = o.folder {
        for l in &robot.links {
            for s in l.visuals.iter().chain(&l.collisions) {
                if let urdf::Geometry::Mesh { filename, .. } = &s.geometry {
                    let path = urdf::resolve_mesh(folder, filename).map_err(|msg| {
                        urdf_err(
                            o,
                            Some(s.line),
                            format!("link \"{}\" <mesh filename>", l.name),
                            msg,
                        )
                    })?;
                    if !path.exists() {
                        warnings.push(format!(
                            "link \"{}\": the mesh `{filename}` is not at {} (drawn as its link's shape instead)",
                            l.name,
                            path.display()
                        ));
                    }
                }
            }
        }
    }
    let name = file
        .and_then(|f| f.name.clone())
        .unwrap_or_else(|| robot.name.clone());
    let vehicle = Vehicle {
        name,
        bodies,
        frames,
        rotors,
        end_effector,
        body_drag_n_s2_m2,
        gravity_m_s2,
        warnings,
    };
    if let Err(msg) = super::check_moving_mass(&vehicle) {
        return Err(urdf_err(o, None, "robot".into(), msg));
    }
    Ok(vehicle)
}

/// Zero, or the middle of a range that excludes zero.
fn default_rest(l: &JointLimits) -> f64 {
    if l.lower <= 0.0 && 0.0 <= l.upper {
        0.0
    } else {
        0.5 * (l.lower + l.upper)
    }
}

fn check_rotor(r: &Rotor) -> Result<(), (&'static str, String)> {
    let checks: [(&'static str, f64, bool); 6] = [
        (
            "thrust_coefficient_n_s2",
            r.thrust_coefficient_n_s2,
            r.thrust_coefficient_n_s2 > 0.0,
        ),
        (
            "moment_coefficient_n_m_s2",
            r.moment_coefficient_n_m_s2,
            r.moment_coefficient_n_m_s2 >= 0.0,
        ),
        (
            "max_speed_rad_s",
            r.max_speed_rad_s,
            r.max_speed_rad_s > 0.0,
        ),
        (
            "time_constant_up_s",
            r.time_constant_up_s,
            r.time_constant_up_s >= 0.0,
        ),
        (
            "time_constant_down_s",
            r.time_constant_down_s,
            r.time_constant_down_s >= 0.0,
        ),
        ("inertia_kg_m2", r.inertia_kg_m2, r.inertia_kg_m2 >= 0.0),
    ];
    for (name, v, ok) in checks {
        if !ok || !v.is_finite() {
            let need = if name == "thrust_coefficient_n_s2" || name == "max_speed_rad_s" {
                "above 0"
            } else {
                "0 or above"
            };
            return Err((name, format!("{v} is not allowed: a finite number {need}")));
        }
    }
    Ok(())
}
