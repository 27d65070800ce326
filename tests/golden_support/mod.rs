//! Golden files of the application's tests: `tests/data/golden/NAME` holds
//! the expected text, and `ARMPLAN_BLESS=1` rewrites it after an intended
//! change (review the diff).

use std::path::Path;

/// Asserts that `actual` equals the golden file `name` (a path below
/// `tests/data/golden`), or writes it under `ARMPLAN_BLESS=1`.
pub fn golden(name: &str, actual: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/golden")
        .join(name);
    if std::env::var_os("ARMPLAN_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; run with ARMPLAN_BLESS=1 to create it",
            path.display()
        )
    });
    assert_eq!(actual, expected, "{} differs", path.display());
}
