//! Regression: two writers of one output file (two `kangaroo road --out s.csv` at once) both
//! wrote `.s.csv.partial` and left interleaved rows. Each writer now writes a temporary file of
//! its own and renames it: the file is always one writer's whole output, and a failed write
//! leaves the earlier file as it was and no temporary file behind.

use kangaroo_sim::output::{write_atomic, write_atomic_via_path};
use std::path::Path;

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("kangaroo-atomic-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial") || n.contains(".partial."))
        .collect()
}

#[test]
fn concurrent_writers_each_leave_one_whole_file() {
    let dir = temp_dir("writers");
    let path = dir.join("s.csv");
    for _round in 0..5 {
        std::thread::scope(|s| {
            for w in 0..8u8 {
                let path = &path;
                s.spawn(move || {
                    write_atomic(path, |f| {
                        for row in 0..2000 {
                            writeln!(f, "{w},{row}")?;
                        }
                        Ok(())
                    })
                    .unwrap()
                });
            }
        });
        let text = std::fs::read_to_string(&path).unwrap();
        let first = text
            .lines()
            .next()
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .to_string();
        assert_eq!(text.lines().count(), 2000);
        assert!(
            text.lines()
                .enumerate()
                .all(|(i, l)| l == format!("{first},{i}")),
            "rows of two writers in one file"
        );
    }
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
}

#[test]
fn a_failed_write_keeps_the_earlier_file_and_no_temporary() {
    let dir = temp_dir("failed");
    let path = dir.join("table.csv");
    write_atomic(&path, |f| f.write_all(b"whole\n")).unwrap();
    let e = write_atomic(&path, |f| {
        f.write_all(b"half")?;
        Err(std::io::Error::other("no space left on device"))
    })
    .unwrap_err();
    assert!(e.to_string().contains("no space"));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "whole\n");
    let e: Result<(), String> = write_atomic_via_path(
        &dir.join("plot.png"),
        |tmp| {
            assert_eq!(
                tmp.extension().unwrap(),
                "png",
                "the writer sees the extension"
            );
            std::fs::write(tmp, b"half a png").unwrap();
            Err("the plot failed".into())
        },
        |e| e.to_string(),
    );
    assert!(e.is_err());
    assert!(
        !dir.join("plot.png").exists(),
        "no plot under its final name"
    );
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
}

#[cfg(unix)]
#[test]
fn a_written_file_has_the_permissions_of_a_created_one() {
    use std::os::unix::fs::PermissionsExt;
    let dir = temp_dir("mode");
    let plain = dir.join("plain");
    std::fs::write(&plain, b"x").unwrap();
    let atomic = dir.join("atomic");
    write_atomic(&atomic, |f| f.write_all(b"x")).unwrap();
    let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&atomic), mode(&plain));
}
