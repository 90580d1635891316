//! The viewer as a person sees it: a real window under Xvfb with Mesa's
//! software Vulkan, a screenshot, and a check that it shows bricks.
#![cfg(feature = "viewer")]

use std::process::Command;

fn have(tool: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {tool}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn the_viewer_renders_bricks_into_a_screenshot() {
    // Never skipped: a test that passes when it cannot run proves nothing.
    assert!(
        have("xvfb-run"),
        "xvfb-run is missing: install xvfb and Mesa's software Vulkan (apt-get install xvfb xauth mesa-vulkan-drivers libvulkan1), as .ci/run does"
    );
    let dir = std::env::temp_dir().join("legolizer-viewer-shot");
    std::fs::create_dir_all(&dir).unwrap();
    let shot = dir.join("heart.png");
    let _ = std::fs::remove_file(&shot);
    let o = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x720x24"])
        .arg(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "view",
            concat!(env!("CARGO_MANIFEST_DIR"), "/assets/models/heart.obj"),
            "-r",
            "16",
        ])
        .arg("--screenshot")
        .arg(&shot)
        .args(["--frames", "90"])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "viewer failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&shot).expect("screenshot written"),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    assert_eq!(pixels.len(), (info.width * info.height) as usize);
    let distinct: std::collections::HashSet<[u8; 3]> =
        pixels.iter().map(|p| [p[0], p[1], p[2]]).collect();
    assert!(
        distinct.len() > 50,
        "a blank or flat frame: {} colours",
        distinct.len()
    );
    // The bricks are light bluish grey, lit: a good share of the middle of
    // the picture must be greyish and brighter than the background.
    let (w, h) = (info.width as usize, info.height as usize);
    let mut brick_like = 0;
    let mut middle = 0;
    for y in h / 4..3 * h / 4 {
        for x in w / 3..2 * w / 3 {
            let p = pixels[y * w + x];
            middle += 1;
            let (r, g, b) = (p[0] as i32, p[1] as i32, p[2] as i32);
            if r > 70 && (r - g).abs() < 40 && (g - b).abs() < 40 {
                brick_like += 1;
            }
        }
    }
    assert!(
        brick_like * 20 > middle,
        "no bricks in view: {brick_like} of {middle} pixels"
    );
}
