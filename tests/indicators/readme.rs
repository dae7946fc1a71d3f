//! The README lists every indicator of the feature stage (every indicator
//! is documented and listed there); this keeps the list in step with
//! `features::FEATURES`.

#[test]
fn readme_lists_every_indicator() {
    let readme = include_str!("../../README.md");
    for def in features::feature_set::FEATURES {
        assert!(
            readme.contains(&format!("`{}`", def.name)),
            "README does not list `{}`",
            def.name
        );
    }
}
