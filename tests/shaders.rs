//! Every WGSL shader parses and validates with naga (no GPU needed).

#[test]
fn every_wgsl_shader_validates() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "wgsl") {
            let src = std::fs::read_to_string(&path).unwrap();
            let module = naga::front::wgsl::parse_str(&src)
                .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&src)));
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::all(),
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{}: {e:?}", path.display()));
            // The entry points the renderer uses exist.
            for ep in ["vs_mesh", "fs_mesh", "vs_line", "fs_line"] {
                assert!(
                    module.entry_points.iter().any(|e| e.name == ep),
                    "{ep} missing in {}",
                    path.display()
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 1, "no shader found in {}", dir.display());
}
