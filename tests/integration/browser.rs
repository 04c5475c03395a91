//! The page in a real browser: headless Chromium driven through ChromeDriver (the W3C
//! WebDriver protocol, spoken with the HTTP client the serve tests use: a few JSON requests,
//! not a WebDriver crate and its compile time). It loads the page, moves a slider with the
//! keyboard, switches the model, clicks a pixel with the mouse, checks the breakdown shown
//! against `/api/pixel`, and saves screenshots into the test target folder.
//!
//! Needs Debian's `chromium` and `chromium-driver` (`/usr/bin/chromium`,
//! `/usr/bin/chromedriver`). Without them the test prints a notice and passes, unless
//! `SHADELAB_BROWSER_TEST=require` (as `.ci/run` sets it), which makes a missing browser a
//! failure.

use serde_json::{Value, json};
use shadelab::projection::{Projector, Viewport};
use shadelab::render::{RenderOptions, prepare, render};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use std::net::{SocketAddr, TcpListener};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// The W3C key code of the right-arrow key.
const ARROW_RIGHT: &str = "\u{E014}";
const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

/// ChromeDriver, ended when dropped.
struct Driver {
    child: Child,
    url: String,
    agent: ureq::Agent,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

impl Driver {
    fn start() -> Driver {
        let port = free_port();
        let child = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .timeout_global(Some(Duration::from_secs(90)))
            .build()
            .into();
        let driver = Driver {
            child,
            url: format!("http://127.0.0.1:{port}"),
            agent,
        };
        let start = Instant::now();
        while driver.call("GET", "/status", None).get("ready") != Some(&Value::Bool(true)) {
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "chromedriver did not become ready"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        driver
    }

    /// One WebDriver command; its `value`.
    fn call(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let url = format!("{}{path}", self.url);
        let response = match (method, body) {
            ("GET", _) => self.agent.get(&url).call(),
            ("DELETE", _) => self.agent.delete(&url).call(),
            (_, body) => self
                .agent
                .post(&url)
                .header("content-type", "application/json")
                .send(body.unwrap_or(json!({})).to_string()),
        };
        let Ok(mut response) = response else {
            return Value::Null;
        };
        let text = response
            .body_mut()
            .with_config()
            .limit(64 << 20)
            .read_to_string()
            .unwrap_or_default();
        let value: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
        value.get("value").cloned().unwrap_or(Value::Null)
    }
}

/// A browser session on a page.
struct Session<'d> {
    driver: &'d Driver,
    id: String,
    _profile: tempfile::TempDir,
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        self.driver.call("DELETE", &format!("/session/{}", self.id), None);
    }
}

impl<'d> Session<'d> {
    fn new(driver: &'d Driver) -> Session<'d> {
        let profile = crate::common::scratch();
        let args = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-dev-shm-usage",
            "--hide-scrollbars",
            "--window-size=1800,1260",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([format!("--user-data-dir={}", profile.path().display())])
        .collect::<Vec<_>>();
        let capabilities = json!({ "capabilities": { "alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": { "binary": CHROMIUM, "args": args },
        }}});
        let value = driver.call("POST", "/session", Some(capabilities));
        let id = value["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("a browser session: {value}"))
            .to_string();
        Session {
            driver,
            id,
            _profile: profile,
        }
    }

    fn call(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        self.driver
            .call(method, &format!("/session/{}{path}", self.id), body)
    }

    fn open(&self, url: &str) {
        self.call("POST", "/url", Some(json!({ "url": url })));
    }

    fn script(&self, script: &str) -> Value {
        self.call(
            "POST",
            "/execute/sync",
            Some(json!({ "script": script, "args": [] })),
        )
    }

    fn element(&self, css: &str) -> Value {
        let found = self.call(
            "POST",
            "/element",
            Some(json!({ "using": "css selector", "value": css })),
        );
        assert!(
            found.get(ELEMENT).is_some(),
            "no element `{css}` on the page: {found}"
        );
        found
    }

    fn element_id(&self, css: &str) -> String {
        self.element(css)[ELEMENT].as_str().unwrap().to_string()
    }

    fn click(&self, css: &str) {
        self.call(
            "POST",
            &format!("/element/{}/click", self.element_id(css)),
            Some(json!({})),
        );
    }

    fn keys(&self, css: &str, keys: &str) {
        self.call(
            "POST",
            &format!("/element/{}/value", self.element_id(css)),
            Some(json!({ "text": keys })),
        );
    }

    fn text(&self, css: &str) -> String {
        let value = self.call("GET", &format!("/element/{}/text", self.element_id(css)), None);
        value.as_str().unwrap_or("").to_string()
    }

    /// A real mouse click at `(x, y)` CSS pixels from the element's centre.
    fn click_at(&self, css: &str, x: f64, y: f64) {
        let element = self.element(css);
        let actions = json!({ "actions": [{
            "type": "pointer", "id": "mouse", "parameters": { "pointerType": "mouse" },
            "actions": [
                { "type": "pointerMove", "origin": element, "x": x.round() as i64, "y": y.round() as i64 },
                { "type": "pointerDown", "button": 0 },
                { "type": "pointerUp", "button": 0 },
            ],
        }]});
        self.call("POST", "/actions", Some(actions));
    }

    /// Waits until the page's counter `name` passes `after` and no request is in flight.
    fn settle(&self, name: &str, after: u64) -> u64 {
        let start = Instant::now();
        loop {
            let v = self.script(&format!(
                "return [Number(document.body.dataset.{name} || 0), document.body.dataset.busy];"
            ));
            let count = v[0].as_u64().unwrap_or(0);
            if count > after && v[1] == "0" {
                return count;
            }
            assert!(
                start.elapsed() < Duration::from_secs(90),
                "the page did not settle ({name} = {v})"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn screenshot(&self, path: &Path) {
        use base64::Engine;
        let data = self.call("GET", "/screenshot", None);
        let png = base64::engine::general_purpose::STANDARD
            .decode(data.as_str().expect("a screenshot"))
            .expect("base64");
        std::fs::write(path, &png).unwrap();
        image::load_from_memory(&png).expect("the screenshot is a PNG");
    }
}

fn browser_missing() -> Option<String> {
    [CHROMIUM, CHROMEDRIVER]
        .iter()
        .find(|p| !Path::new(p).exists())
        .map(|p| format!("{p} is not installed (apt-get install chromium chromium-driver)"))
}

/// Where the screenshots go: the test target folder (kept after the run, for a person to look at).
fn screenshots() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("serve-screenshots");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The pixel of a 512 × 512 render of the default scene where the sphere's centre shows.
fn sphere_pixel() -> (u32, u32) {
    let mut scene = Scene::default_scene();
    (scene.width, scene.height) = (512, 512);
    let prepared = prepare(&scene).unwrap();
    let projector = Projector::new(&prepared.camera, Viewport::new(512, 512).unwrap());
    let centre = projector.project_point(glam::DVec3::new(-0.3, 1.2, 0.8)).unwrap();
    let (x, y) = (centre.x as u32, centre.y as u32);
    let fb = render(&prepared, &RenderOptions::new(ShadingModel::Gouraud))
        .unwrap()
        .framebuffer;
    assert!(fb.is_covered(x, y), "the sphere covers ({x}, {y})");
    (x, y)
}

fn server() -> SocketAddr {
    shadelab::serve::spawn_local().expect("the server binds")
}

#[test]
fn the_page_in_headless_chromium_moves_a_slider_switches_models_and_breaks_down_a_clicked_pixel() {
    if let Some(why) = browser_missing() {
        if std::env::var("SHADELAB_BROWSER_TEST").as_deref() == Ok("require") {
            panic!("SHADELAB_BROWSER_TEST=require, but {why}");
        }
        eprintln!("notice: the browser test is skipped: {why}");
        return;
    }
    let address = server();
    let driver = Driver::start();
    let page = Session::new(&driver);
    page.open(&format!("http://{address}/"));
    let frames = page.settle("frames", 0);
    assert_eq!(page.text("#frames .caption .name"), "Phong");
    assert!(
        page.text("#frames .caption .counts")
            .contains("evaluations (1 per pixel)")
    );

    // Move the k_d slider with the keyboard: five steps of 0.01.
    let before = page.text("#kd-out");
    page.keys("#kd-strength", &ARROW_RIGHT.repeat(5));
    let frames = page.settle("frames", frames);
    let after = page.text("#kd-out");
    assert_ne!(before, after, "the slider moved");
    assert!(
        after.starts_with("0.75,"),
        "k_d's strength went from 0.7 to 0.75: {after}"
    );
    let search = page.script("return location.search;");
    assert!(
        search.as_str().unwrap().contains("kd=0.75"),
        "the URL holds the state: {search}"
    );

    // Switch to Gouraud.
    page.click("#model-gouraud");
    let _ = page.settle("frames", frames);
    assert_eq!(page.text("#frames .caption .name"), "Gouraud");
    assert!(page.text("#frames .caption .counts").contains("(1 per vertex)"));

    // Click a pixel on the sphere.
    let (x, y) = sphere_pixel();
    let rect = page.script("const r = document.querySelector('#frames img').getBoundingClientRect(); return [r.width, r.height];");
    let (w, h) = (rect[0].as_f64().unwrap(), rect[1].as_f64().unwrap());
    let to_css = |p: u32, size: f64| (p as f64 + 0.5) / 512.0 * size - size / 2.0;
    page.click_at("#frames img", to_css(x, w), to_css(y, h));
    page.settle("pixels", 0);
    let shown = page.script(
        "const b = document.getElementById('breakdown').dataset; return [Number(b.x), Number(b.y), b.model];",
    );
    let (sx, sy) = (
        shown[0].as_u64().unwrap() as u32,
        shown[1].as_u64().unwrap() as u32,
    );
    assert!(
        sx.abs_diff(x) <= 1 && sy.abs_diff(y) <= 1,
        "clicked ({x}, {y}), the page took ({sx}, {sy})"
    );
    assert_eq!(shown[2], "gouraud");

    // The numbers shown are the API's.
    let search = page
        .script("return location.search;")
        .as_str()
        .unwrap()
        .to_string();
    let query: Vec<String> = search
        .trim_start_matches('?')
        .split('&')
        .filter(|kv| !kv.starts_with("model="))
        .map(str::to_string)
        .collect();
    let url = format!("http://{address}/api/pixel?{}&model=gouraud", query.join("&"));
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .http_status_as_error(false)
        .build()
        .into();
    let text = agent
        .get(&url)
        .call()
        .unwrap()
        .body_mut()
        .read_to_string()
        .unwrap();
    let pixel: Value = serde_json::from_str(&text).unwrap();
    let breakdown = page.text("#breakdown");
    let fmt = |v: &Value| format!("{:.5}", v.as_f64().unwrap());
    for channel in pixel["total"].as_array().unwrap() {
        assert!(
            breakdown.contains(&fmt(channel)),
            "the total's {} is shown:\n{breakdown}",
            fmt(channel)
        );
    }
    let reference = &pixel["reference"]["total"];
    assert!(
        breakdown.contains(&fmt(&reference[0])),
        "the reference's total is shown:\n{breakdown}"
    );
    // (Headings are upper-cased by the style sheet: compare without case.)
    let lower = breakdown.to_lowercase();
    for label in [
        "n·l",
        "v·r",
        "diffuse",
        "specular",
        "total",
        "reference",
        "weight",
    ] {
        assert!(lower.contains(label), "`{label}` in the breakdown:\n{breakdown}");
    }
    page.screenshot(&screenshots().join("gouraud-pixel.png"));

    // Phong, with the pixel kept, for the picture in the docs.
    page.click("#model-phong");
    page.settle("pixels", 1);
    assert!(page.text("#breakdown").contains("As shadelab eval prints it"));
    page.screenshot(&screenshots().join("phong-pixel.png"));
    eprintln!("screenshots in {}", screenshots().display());
}
