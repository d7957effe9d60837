//! The checked-in model descriptions under `modelDescription/` are what the variable tables
//! generate, and the GUID follows the interface.

use std::path::Path;

use rotorblade::fmi::description::Description;

#[test]
fn checked_in_descriptions_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let models = rotorblade::models::all().expect("the model table builds");
    // One file per model and variant, and no file of a model that is gone.
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|f| f.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut expected: Vec<String> = models
        .iter()
        .map(|m| format!("{}.xml", m.description.info.model_identifier))
        .collect();
    on_disk.sort();
    expected.sort();
    assert_eq!(
        on_disk, expected,
        "modelDescription/ holds other files than the models and variants; run `make descriptions`"
    );
    for m in models {
        let id = m.description.info.model_identifier;
        let path = dir.join(format!("{id}.xml"));
        let on_disk = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; run `make descriptions`", path.display()));
        assert!(
            on_disk == m.description.to_xml(),
            "{} is stale: the variable table changed; run `make descriptions` and commit the result",
            path.display()
        );
    }
}

#[test]
fn tables_pass_their_own_checks() {
    for m in rotorblade::models::all().expect("the model table builds") {
        m.description
            .check()
            .unwrap_or_else(|e| panic!("{}: {e}", m.description.info.model_identifier));
        assert_eq!(m.guid, m.description.guid());
        assert!(
            m.description
                .to_xml()
                .contains(&format!("guid=\"{}\"", m.guid))
        );
    }
}

#[test]
fn the_guid_changes_with_the_interface() {
    for m in rotorblade::models::all().expect("the model table builds") {
        let base = m.description.guid();
        let mut changed: Description = m.description.clone();
        changed.variables[0].description.push_str(" (changed)");
        assert_ne!(changed.guid(), base, "a changed description kept its GUID");
        let mut renamed = m.description.clone();
        renamed
            .variables
            .last_mut()
            .unwrap()
            .name
            .push_str("_renamed");
        assert_ne!(renamed.guid(), base);
        // The same table always gives the same GUID (it is a hash, not a random number).
        assert_eq!(m.description.clone().guid(), base);
    }
}
