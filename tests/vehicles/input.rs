//! Bad vehicles: each a clear error naming the element and its line, never a panic or a hang.

use qms::vehicle::builtin::{from_urdf_text, load, load_file};
use std::fmt::Write;

/// A minimal valid quadrotor's URDF around `extra` (links and joints added to it).
fn quad(extra: &str) -> String {
    let mut s = String::from(
        r#"<?xml version="1.0"?>
<robot name="t">
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.02"/></inertial>
  </link>
"#,
    );
    for k in 0..4 {
        let a = k as f64 * std::f64::consts::FRAC_PI_2;
        let _ = write!(
            s,
            r#"  <link name="r{k}"/>
  <joint name="r{k}_joint" type="continuous"><parent link="base_link"/><child link="r{k}"/><origin xyz="{} {} 0"/><axis xyz="0 0 1"/></joint>
  <gazebo><plugin name="m{k}" filename="librotors_gazebo_motor_model.so"><jointName>r{k}_joint</jointName><turningDirection>{}</turningDirection><motorConstant>8.5e-6</motorConstant><momentConstant>0.016</momentConstant><maxRotVelocity>838</maxRotVelocity></plugin></gazebo>
"#,
            0.2 * qms::math::cos(a),
            0.2 * qms::math::sin(a),
            if k % 2 == 0 { "ccw" } else { "cw" }
        );
    }
    s.push_str(extra);
    s.push_str("</robot>\n");
    s
}

fn error(text: &str) -> String {
    match from_urdf_text(text, None) {
        Ok(v) => panic!("accepted: {}", v.name),
        Err(e) => e.to_string(),
    }
}

fn has(message: &str, parts: &[&str]) {
    for p in parts {
        assert!(message.contains(p), "`{message}` does not say `{p}`");
    }
}

#[test]
fn the_minimal_quadrotor_is_accepted() {
    let v = from_urdf_text(&quad(""), None).unwrap();
    assert_eq!(v.rotors.len(), 4);
    assert_eq!(v.joint_count(), 0);
}

#[test]
fn malformed_xml_names_its_line() {
    let text = quad("  <link name=\"x\">\n  <joint>\n");
    has(&error(&text), &["not well-formed XML", "line 2"]);
}

#[test]
fn a_cycle_is_refused() {
    let extra = r#"  <link name="a"/><link name="b"/>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="ba" type="revolute"><parent link="b"/><child link="a"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
"#;
    has(&error(&quad(extra)), &["cycle"]);
}

#[test]
fn two_roots_are_refused_naming_both() {
    let extra = "  <link name=\"stray\"/>\n";
    has(
        &error(&quad(extra)),
        &[
            "2 links have no parent joint",
            "\"base_link\"",
            "\"stray\"",
            "line",
        ],
    );
}

#[test]
fn a_missing_parent_is_named() {
    let extra = r#"  <link name="a"/>
  <joint name="j" type="fixed"><parent link="nowhere"/><child link="a"/></joint>
"#;
    has(
        &error(&quad(extra)),
        &["joint \"j\" <parent>", "\"nowhere\" is not a link"],
    );
}

#[test]
fn a_negative_mass_is_refused() {
    let extra = r#"  <link name="a"><inertial><mass value="-0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial></link>
  <joint name="j" type="fixed"><parent link="base_link"/><child link="a"/></joint>
"#;
    has(&error(&quad(extra)), &["link \"a\" <inertial>", "below 0"]);
}

#[test]
fn nan_and_infinity_are_refused() {
    for bad in ["nan", "inf", "-inf", "1e999"] {
        let extra = format!(
            "  <link name=\"a\"><inertial><mass value=\"{bad}\"/></inertial></link>\n  <joint name=\"j\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"a\"/></joint>\n"
        );
        has(&error(&quad(&extra)), &["<mass value>", "finite"]);
    }
}

#[test]
fn an_inertia_that_is_not_positive_definite_is_refused() {
    let extra = r#"  <link name="a"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="5e-4" iyy="1e-4" izz="1e-4"/></inertial></link>
  <joint name="j" type="fixed"><parent link="base_link"/><child link="a"/></joint>
"#;
    has(
        &error(&quad(extra)),
        &["not positive semi-definite", "link \"a\""],
    );
}

#[test]
fn a_zero_length_axis_is_refused() {
    let extra = r#"  <link name="a"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base_link"/><child link="a"/><axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
"#;
    has(
        &error(&quad(extra)),
        &["joint \"j\" <axis xyz>", "zero length"],
    );
}

#[test]
fn lower_above_upper_is_refused() {
    let extra = r#"  <link name="a"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base_link"/><child link="a"/><axis xyz="1 0 0"/><limit lower="1" upper="-1" effort="1" velocity="1"/></joint>
"#;
    has(
        &error(&quad(extra)),
        &["joint \"j\" <limit>", "lower (1) is above upper (-1)"],
    );
}

#[test]
fn a_plugin_naming_no_joint_is_refused() {
    let extra = r#"  <gazebo><plugin name="m9" filename="librotors_gazebo_motor_model.so"><jointName>ghost</jointName><turningDirection>cw</turningDirection><motorConstant>8.5e-6</motorConstant><momentConstant>0.016</momentConstant><maxRotVelocity>838</maxRotVelocity></plugin></gazebo>
"#;
    has(
        &error(&quad(extra)),
        &["motor plugin <jointName>", "\"ghost\"", "line"],
    );
}

#[test]
fn a_joint_that_moves_no_mass_is_refused() {
    let extra = r#"  <link name="a"/>
  <joint name="j" type="revolute"><parent link="base_link"/><child link="a"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
"#;
    has(&error(&quad(extra)), &["joint \"j\" moves no mass"]);
}

#[test]
fn an_entity_bomb_is_refused_before_any_expansion() {
    let mut bomb =
        String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n <!ENTITY lol \"lol\">\n");
    for k in 1..10 {
        let prev = if k == 1 {
            "lol".to_string()
        } else {
            format!("lol{}", k - 1)
        };
        let _ = writeln!(
            bomb,
            " <!ENTITY lol{k} \"{}\">",
            format!("&{prev};").repeat(10)
        );
    }
    bomb.push_str("]>\n<robot name=\"&lol9;\"><link name=\"base_link\"/></robot>\n");
    has(&error(&bomb), &["document type declaration"]);
}

#[test]
fn a_10000_link_chain_is_refused_quickly() {
    let mut extra = String::new();
    let mut parent = "base_link".to_string();
    for k in 0..10_000 {
        let _ = writeln!(
            extra,
            "  <link name=\"l{k}\"><inertial><mass value=\"0.01\"/><inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-6\"/></inertial></link>\n  <joint name=\"j{k}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"l{k}\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
        );
        parent = format!("l{k}");
    }
    has(&error(&quad(&extra)), &["more than 1000 links"]);
}

#[test]
fn a_50_mb_file_is_refused_without_reading_it() {
    let dir = std::env::temp_dir().join(format!("qms-vehicle-big-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("big.urdf");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(50 << 20).unwrap();
    let e = load_file(&path).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    has(&e, &["big.urdf", "52428800 bytes", "at most 16 MiB"]);
}

#[test]
fn a_mesh_leaving_the_vehicles_folder_is_refused() {
    let dir = std::env::temp_dir().join(format!("qms-vehicle-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for bad in [
        "../../etc/passwd.stl",
        "/etc/passwd.stl",
        "package://p/../../x.dae",
    ] {
        let extra = format!(
            "  <link name=\"a\"><visual><geometry><mesh filename=\"{bad}\"/></geometry></visual></link>\n  <joint name=\"j\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"a\"/></joint>\n"
        );
        let path = dir.join("v.urdf");
        std::fs::write(&path, quad(&extra)).unwrap();
        let e = load_file(&path).unwrap_err().to_string();
        has(&e, &["<mesh filename>", "vehicle's folder"]);
    }
    // Inside the folder and missing: a warning, not an error.
    let extra = "  <link name=\"a\"><visual><geometry><mesh filename=\"package://p/meshes/a.dae\"/></geometry></visual></link>\n  <joint name=\"j\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"a\"/></joint>\n";
    let path = dir.join("v.urdf");
    std::fs::write(&path, quad(extra)).unwrap();
    let v = load_file(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        v.warnings.iter().any(|w| w.contains("meshes/a.dae")),
        "{:?}",
        v.warnings
    );
}

#[test]
fn xacro_is_refused_with_the_expansion_to_run() {
    let text = "<?xml version=\"1.0\"?>\n<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<xacro:property name=\"m\" value=\"1\"/>\n</robot>\n";
    has(&error(text), &["xacro", "pip install xacro"]);
}

#[test]
fn an_unknown_name_says_what_is_there() {
    let e = load("nonesuch").unwrap_err().to_string();
    has(&e, &["neither a built-in vehicle", "paper", "hexa-arm3"]);
}

#[test]
fn a_vehicle_file_error_names_its_field_and_line() {
    let dir = std::env::temp_dir().join(format!("qms-vehicle-toml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("v.urdf"), quad("")).unwrap();
    let cases = [
        ("urdf = \"v.urdf\"\nmass = 3\n", "unknown field `mass`"),
        (
            "urdf = \"v.urdf\"\n[end_effector]\nlink = \"nope\"\n",
            "end_effector.link",
        ),
        ("urdf = \"missing.urdf\"\n", "missing.urdf"),
        (
            "urdf = \"v.urdf\"\n[[rotors]]\nname = \"a\"\nposition_m = [0, 0, 0]\ndirection = \"up\"\nthrust_coefficient_n_s2 = 1e-5\nmoment_constant_m = 0.01\nmax_speed_rad_s = 800\n",
            "rotors[0].direction",
        ),
    ];
    for (text, want) in cases {
        let path = dir.join("v.toml");
        std::fs::write(&path, text).unwrap();
        let e = load_file(&path).unwrap_err().to_string();
        has(&e, &[want]);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_built_ins_names_are_listed_in_order() {
    let names: Vec<&str> = qms::vehicle::builtin::BUILTINS
        .iter()
        .map(|b| b.name)
        .collect();
    assert_eq!(names, qms::vehicle::builtin::BUILTIN_NAMES);
}

#[test]
fn every_built_in_loads_without_warnings() {
    for b in qms::vehicle::builtin::BUILTINS {
        let v = b.load().unwrap_or_else(|e| panic!("{}: {e}", b.name));
        assert!(v.warnings.is_empty(), "{}: {:?}", b.name, v.warnings);
        assert!((3..=12).contains(&v.rotors.len()));
    }
}
