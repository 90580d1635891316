//! The benchmark command, in its quick form, so it cannot rot: every row is
//! produced and every run's invariants hold (the command fails otherwise).

use std::process::Command;

#[test]
fn the_quick_benchmark_produces_every_row() {
    let dir = std::env::temp_dir().join("legolizer-bench-quick");
    std::fs::create_dir_all(&dir).unwrap();
    let (md, json, png) = (dir.join("b.md"), dir.join("b.json"), dir.join("b.png"));
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "bench",
            "--quick",
            "--out",
            md.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ])
        .args(["--plot", png.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&md).unwrap();
    for model in [
        "heart",
        "stick-figure",
        "sphere",
        "block-6x2x6",
        "block-6x3x6",
    ] {
        assert!(text.contains(&format!("| {model} |")), "no row for {model}");
    }
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(doc["runs"].as_array().unwrap().len(), 5);
    assert_eq!(doc["pressure"].as_array().unwrap().len(), 8);
    // Every sample model gets a buildability row, whose verdicts add up.
    let rows = doc["buildability"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    for row in rows {
        let verdicts: u64 = ["builds", "tips", "tears", "proven", "loose"]
            .iter()
            .map(|k| row[k].as_u64().unwrap())
            .sum();
        assert_eq!(verdicts, row["runs"].as_u64().unwrap(), "{row}");
    }
    for row in doc["pressure"].as_array().unwrap() {
        assert_eq!(row["one_piece"], row["seeds"], "{row}");
    }
    assert_eq!(doc["connectivity"].as_array().unwrap().len(), 3);
    // The samples at resolution 16 end in one piece on both quick seeds.
    let one_piece = doc["one_piece"].as_array().unwrap();
    assert_eq!(one_piece.len(), 3);
    for row in one_piece {
        assert_eq!(row["one_piece"], row["seeds"], "{row}");
    }
    // Every sample has its instructions row, each bricks-placed-below
    // counted no more than there are, and steps of at most 6 bricks.
    let instructions = doc["instructions"].as_array().unwrap();
    assert_eq!(instructions.len(), 5);
    for row in instructions {
        assert!(row["steps"]["max"].as_u64().unwrap() <= 6, "{row}");
        assert!(
            row["with_nothing_beneath"].as_array().unwrap().len() as u64
                <= row["placed_below"].as_u64().unwrap()
        );
    }
    // Every sample has its stability row; a repair never raises the
    // largest share, and the samples all stand.
    let stability = doc["stability"].as_array().unwrap();
    assert_eq!(stability.len(), 5);
    for row in stability {
        assert_eq!(row["stands"], true, "{row}");
        if let (Some(before), Some(after)) = (
            row["utilisation_before"].as_f64(),
            row["utilisation"].as_f64(),
        ) {
            assert!(after <= before, "{row}");
        }
    }
    for run in doc["runs"].as_array().unwrap() {
        assert!(run["bricks"].as_u64().unwrap() > 0);
        assert!(run["voxels"].as_u64().unwrap() >= run["bricks"].as_u64().unwrap());
    }
}
