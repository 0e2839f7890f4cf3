//! An offscreen frame of the 3D view on a software adapter (lavapipe here and in CI): the
//! vehicle is drawn where the camera says it is.
#![cfg(feature = "app")]

use eframe::wgpu;
use qms::app::camera::OrbitCamera;
use qms::app::render::render_offscreen;
use qms::app::scene::{Visuals, build_scene};
use qms::interactive::Session;
use qms::scenario::Scenario;

fn device() -> (wgpu::Device, wgpu::Queue, String) {
    // Backends from WGPU_BACKEND when set (vulkan: lavapipe; gl: llvmpipe), else the defaults.
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::LowPower,
        ..Default::default()
    }))
    .expect(
        "no wgpu adapter: install Mesa's Vulkan drivers (Debian mesa-vulkan-drivers, lavapipe); \
         scripts/test.sh does",
    );
    let name = format!("{:?}", adapter.get_info());
    let (device, queue) =
        pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .expect("a device on the adapter");
    (device, queue, name)
}

fn pixel(img: &[u8], w: u32, x: u32, y: u32) -> [u8; 3] {
    let i = ((y * w + x) * 4) as usize;
    [img[i], img[i + 1], img[i + 2]]
}

#[test]
fn the_vehicle_is_drawn_where_it_should_be() {
    let (device, queue, adapter) = device();
    eprintln!("adapter: {adapter}");
    let session = Session::new(Scenario::paper());
    let (w, h) = (480u32, 360u32);
    // Look at the vehicle from the side and above.
    let q = session.focused().state.plant.q;
    let camera = OrbitCamera {
        target: [q[0], q[1], q[2]],
        distance_m: 1.6,
        ..OrbitCamera::default()
    };
    let frame = build_scene(
        &session,
        &camera,
        f64::from(w) / f64::from(h),
        &Visuals::default(),
    );
    let img = render_offscreen(&device, &queue, &frame, w, h);
    assert_eq!(img.len(), (w * h * 4) as usize);
    // The body is at the image centre (the camera's target): dark pixels there.
    let centre = camera
        .project([q[0], q[1], q[2]], [f64::from(w), f64::from(h)])
        .unwrap();
    let (cx, cy) = (centre[0].round() as u32, centre[1].round() as u32);
    let dark_near = |x0: u32, y0: u32, r: i32| {
        let mut n = 0;
        for dy in -r..=r {
            for dx in -r..=r {
                let (x, y) = ((x0 as i32 + dx) as u32, (y0 as i32 + dy) as u32);
                let p = pixel(&img, w, x, y);
                if p.iter().all(|&c| c < 110) {
                    n += 1;
                }
            }
        }
        n
    };
    let at_body = dark_near(cx, cy, 6);
    assert!(
        at_body > 60,
        "only {at_body} dark pixels around the body at ({cx}, {cy})"
    );
    // A rotor is drawn 0.2235 m out along body x (rotor 1), away from the centre.
    let rotor1 = camera
        .project(
            [q[0] + 0.2235, q[1], q[2] + 0.03],
            [f64::from(w), f64::from(h)],
        )
        .unwrap();
    let p = pixel(&img, w, rotor1[0].round() as u32, rotor1[1].round() as u32);
    assert!(
        p != [255, 255, 255],
        "rotor 1 is drawn at {rotor1:?}: {p:?}"
    );
    // The image corner is background (white clear colour or the light grid), not vehicle.
    let corner = pixel(&img, w, 3, 3);
    assert!(corner.iter().all(|&c| c > 150), "corner {corner:?}");
    // Moving the camera's target moves the vehicle in the image: it leaves the centre.
    let shifted = OrbitCamera {
        target: [q[0] + 0.6, q[1] + 0.6, q[2]],
        ..camera
    };
    let frame = build_scene(
        &session,
        &shifted,
        f64::from(w) / f64::from(h),
        &Visuals::default(),
    );
    let img2 = render_offscreen(&device, &queue, &frame, w, h);
    let n = {
        let mut n = 0;
        for dy in -6i32..=6 {
            for dx in -6i32..=6 {
                let i = (((cy as i32 + dy) as u32 * w + (cx as i32 + dx) as u32) * 4) as usize;
                if img2[i..i + 3].iter().all(|&c| c < 110) {
                    n += 1;
                }
            }
        }
        n
    };
    assert!(
        n < at_body / 4,
        "the centre still shows the vehicle ({n} dark pixels)"
    );
    // Keep a copy to look at (PPM, no encoder needed).
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("offscreen.ppm");
    let mut ppm = format!("P6\n{w} {h}\n255\n").into_bytes();
    for px in img.chunks(4) {
        ppm.extend_from_slice(&px[..3]);
    }
    std::fs::write(out, ppm).unwrap();
}
