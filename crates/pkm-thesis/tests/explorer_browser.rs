//! The explorer page in a real browser: headless Chromium driven through chromedriver's
//! WebDriver HTTP API (a small client over `std::net::TcpStream`), on the chapter-2 explorer
//! of `pkm reproduce --quick` (its 3-PRR study, 20 designs x 15 generations, seed 1, run here
//! through the same report code: about 5 s in the test profile). A real click on a point of
//! the scatter must fill the detail panel with that design's values from the page's JSON data; a
//! screenshot is saved under the test's output folder.
//!
//! Skipped, with a message, only when `/usr/bin/chromium` or `/usr/bin/chromedriver` is
//! absent; `.ci/run` installs both (Debian's `chromium` and `chromium-driver`).

use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use pkm_design::Prr3StudyParams;
use pkm_thesis::prr3_synthesis::{Budget, prr3_report, run_prr3_study};
use serde_json::{Value, json};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// The key of a WebDriver element reference (W3C WebDriver, sec. 12).
const ELEMENT: &str = "element-6066-11e4-a52e-4f735466cecf";

/// One HTTP/1.1 request to `127.0.0.1:port`, the response body parsed as JSON.
fn http(port: u16, method: &str, path: &str, body: Option<&Value>) -> std::io::Result<Value> {
    let mut stream = TcpStream::connect(("127.0.0.1", port))?;
    stream.set_read_timeout(Some(Duration::from_secs(60)))?;
    let body = body.map(Value::to_string).unwrap_or_default();
    write!(
        stream,
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )?;
    // chromedriver keeps the connection open: read the head, then Content-Length bytes
    let mut response = Vec::new();
    let mut buffer = [0u8; 65536];
    let complete = |r: &[u8]| -> bool {
        let text = String::from_utf8_lossy(r);
        let Some((head, body)) = text.split_once("\r\n\r\n") else {
            return false;
        };
        let head = head.to_ascii_lowercase();
        match head
            .lines()
            .find_map(|l| l.strip_prefix("content-length:"))
            .and_then(|n| n.trim().parse::<usize>().ok())
        {
            Some(n) => body.len() >= n,
            None => head.contains("chunked") && body.ends_with("0\r\n\r\n"),
        }
    };
    while !complete(&response) {
        let n = stream.read(&mut buffer)?;
        if n == 0 {
            break;
        }
        response.extend_from_slice(&buffer[..n]);
    }
    let text = String::from_utf8_lossy(&response);
    let (head, rest) = text.split_once("\r\n\r\n").unwrap_or((&text, ""));
    let body = if head
        .to_ascii_lowercase()
        .contains("transfer-encoding: chunked")
    {
        dechunk(rest)
    } else {
        rest.to_owned()
    };
    serde_json::from_str(&body).map_err(std::io::Error::other)
}

/// The body of a chunked HTTP response.
fn dechunk(mut rest: &str) -> String {
    let mut out = String::new();
    while let Some((size, after)) = rest.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        if n == 0 || after.len() < n {
            break;
        }
        out.push_str(&after[..n]);
        rest = after[n..].trim_start_matches("\r\n");
    }
    out
}

/// A WebDriver session of chromedriver (killed on drop).
struct Browser {
    driver: Child,
    port: u16,
    session: String,
}

impl Browser {
    fn start(profile: &Path) -> Browser {
        let port = TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .unwrap()
            .port();
        let driver = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        // built first, so that its drop stops chromedriver whatever fails next
        let mut browser = Browser {
            driver,
            port,
            session: String::new(),
        };
        let started = Instant::now();
        while http(port, "GET", "/status", None)
            .ok()
            .and_then(|s| s["value"]["ready"].as_bool())
            != Some(true)
        {
            assert!(
                started.elapsed() < Duration::from_secs(20),
                "chromedriver did not start"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let args = [
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=1400,1200",
        ]
        .iter()
        .map(|s| (*s).to_owned())
        .chain([format!("--user-data-dir={}", profile.display())])
        .collect::<Vec<_>>();
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": CHROMIUM, "args": args}
        }}});
        let reply = browser.call("POST", "/session", Some(&caps));
        browser.session = reply["sessionId"].as_str().unwrap_or_default().to_owned();
        assert!(!browser.session.is_empty(), "no session: {reply}");
        browser
    }

    /// A WebDriver command on the session (`path` after `/session/{id}`, or absolute).
    fn call(&self, method: &str, path: &str, body: Option<&Value>) -> Value {
        let path = if path.starts_with("/session") {
            path.to_owned()
        } else {
            format!("/session/{}{path}", self.session)
        };
        let reply = http(self.port, method, &path, body).unwrap();
        reply["value"].clone()
    }

    fn find(&self, css: &str) -> Option<String> {
        let v = self.call(
            "POST",
            "/element",
            Some(&json!({"using": "css selector", "value": css})),
        );
        v[ELEMENT].as_str().map(str::to_owned)
    }

    fn text(&self, element: &str) -> String {
        self.call("GET", &format!("/element/{element}/text"), None)
            .as_str()
            .unwrap_or_default()
            .to_owned()
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        if !self.session.is_empty() {
            let _ = http(
                self.port,
                "DELETE",
                &format!("/session/{}", self.session),
                None,
            );
        }
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

/// Standard base64 (RFC 4648) to bytes.
fn base64(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' => Some(62),
        b'/' => Some(63),
        _ => None,
    };
    let digits: Vec<u8> = text.bytes().filter_map(value).collect();
    let mut out = Vec::with_capacity(digits.len() * 3 / 4);
    for chunk in digits.chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &d)| n | u32::from(d) << (18 - 6 * k));
        out.extend(&n.to_be_bytes()[1..chunk.len()]);
    }
    out
}

/// The JSON data of an explorer page.
fn page_data(html: &str) -> Value {
    let start = html.find("<script id=\"explorer-data\"").unwrap();
    let body = &html[start..];
    let body = &body[body.find('>').unwrap() + 1..body.find("</script>").unwrap()];
    serde_json::from_str(body).unwrap()
}

fn output_folder() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("explorer_browser");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_click_on_a_point_shows_its_design_in_the_detail_panel() {
    if !(Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists()) {
        eprintln!(
            "SKIPPED: {CHROMIUM} or {CHROMEDRIVER} is absent (apt-get install chromium chromium-driver; .ci/run installs them)"
        );
        return;
    }
    // the chapter-2 study of `pkm reproduce --quick` (default parameters, 20 designs x 15
    // generations, seed 1): the page is the one that command writes
    let budget = Budget {
        population: 20,
        generations: 15,
    };
    let outcome = run_prr3_study(&Prr3StudyParams::default(), budget, 1, None).unwrap();
    assert!(outcome.front.len() >= 2, "a front to explore");
    let report = prr3_report(&outcome).unwrap();
    let html = &report
        .files
        .iter()
        .find(|f| f.name == "explorer.html")
        .unwrap()
        .contents;
    assert!(html.len() < 1 << 20, "{} bytes", html.len());
    assert!(
        !html.contains("<script src") && !html.contains("<link"),
        "no external resource"
    );
    let dir = output_folder();
    let page = dir.join("explorer.html");
    std::fs::write(&page, html).unwrap();
    let data = page_data(html);
    let rows = data["rows"].as_array().unwrap();
    let columns = data["columns"].as_array().unwrap();
    assert_eq!(rows.len(), outcome.front.len());

    let browser = Browser::start(&dir.join("profile"));
    browser.call(
        "POST",
        "/url",
        Some(&json!({"url": format!("file://{}", page.display())})),
    );
    assert!(
        browser.find("circle.point").is_some(),
        "the scatter is drawn"
    );
    // the last design (the largest m_t): a real click on its point, then the panel's values
    let row = rows.len() - 1;
    let point = browser
        .find(&format!("circle.point[data-row=\"{row}\"]"))
        .unwrap();
    let clicked = browser.call("POST", &format!("/element/{point}/click"), Some(&json!({})));
    assert!(clicked.is_null(), "click refused: {clicked}");
    let detail = browser.find("#detail").unwrap();
    let heading = browser.find("#detail h2").unwrap();
    assert_eq!(browser.text(&heading), rows[row]["label"].as_str().unwrap());
    let mut checked = 0;
    for (j, c) in columns.iter().enumerate() {
        let name = c["name"].as_str().unwrap();
        let cell = browser
            .find(&format!("#detail td.value[data-column=\"{name}\"]"))
            .unwrap_or_else(|| panic!("no value of {name}"));
        let shown = browser.text(&cell);
        match rows[row]["values"][j].as_f64() {
            Some(v) => {
                let read: f64 = shown.parse().unwrap_or(f64::NAN);
                // six significant digits
                assert!(
                    (read - v).abs() <= 5e-6 * v.abs() + 1e-300,
                    "{name}: shown {shown}, data {v}"
                );
                checked += 1;
            }
            None => assert_eq!(shown, "-", "{name}"),
        }
    }
    assert!(checked >= 7, "variables and objectives at least");
    assert!(
        browser.find("#drawing svg g.joint").is_some(),
        "the design's drawing"
    );
    assert!(!browser.text(&detail).is_empty());
    let png = base64(browser.call("GET", "/screenshot", None).as_str().unwrap());
    assert_eq!(&png[..4], b"\x89PNG");
    std::fs::write(dir.join("explorer.png"), png).unwrap();
    eprintln!("screenshot: {}", dir.join("explorer.png").display());
}
