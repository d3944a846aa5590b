//! End-to-end tests of `mien studio` without a browser: what it serves, what it
//! refuses, what it computes, and its errors for bad input.

mod studio_support;
mod support;

use studio_support::Studio;
use support::{mien, root, scratch};

#[test]
fn serves_its_page_the_face_and_the_voice_by_id_and_nothing_else() {
    let studio = Studio::start(&["timelines/greeting.ron"]);
    let (status, page) = studio.request("GET", "/", "");
    assert_eq!(status, 200);
    assert!(page.contains(r#"data-testid="face-view""#), "{page}");
    assert_eq!(studio.request("GET", "/studio.js", "").0, 200);
    assert_eq!(studio.request("GET", "/vendor/three.module.js", "").0, 200);
    let (status, face) = studio.request("GET", "/face", "");
    assert_eq!(status, 200);
    assert!(face.starts_with("glTF"));
    let (status, voice) = studio.request("GET", "/voice/0", "");
    assert_eq!(status, 200);
    assert!(voice.starts_with("RIFF"), "the greeting's WAV");
    assert_eq!(
        studio.request("GET", "/voice/1", "").0,
        404,
        "the greeting has one voice"
    );
    for target in [
        "/../../etc/passwd",
        "/%2e%2e/%2e%2e/etc/passwd",
        "/..%2F..%2Fetc%2Fpasswd",
        "/voice/../../../etc/passwd",
        "/voice/0/../../../../etc/passwd",
        "/voice/%2e%2e%2fgreeting.ron",
        "/timelines/greeting.ron",
        "/assets/voices/en_greeting.wav",
        "/face/..%2f..%2fCargo.toml",
    ] {
        let (status, body) = studio.request("GET", target, "");
        assert_eq!(status, 404, "{target}: {body}");
        assert!(
            !body.contains("root:") && !body.contains("version"),
            "{target}: {body}"
        );
    }
    assert_eq!(studio.request("PUT", "/face", "").0, 405);
    assert_eq!(
        studio.request_as("attacker.example:80", "GET", "/", "").0,
        403,
        "a page elsewhere that points its name here is refused"
    );
}

#[test]
fn serves_a_web_packed_face_as_mien_draws_it() {
    // meshopt, quantized attributes and a KTX2 texture: the page's stock glTF loader
    // reads none of them, so /face is the face mien decoded, upright, with its texture
    // as PNG and each mesh naming its slice of the weights.
    let studio = Studio::start(&[
        "timelines/greeting.ron",
        "--face",
        "tests/fixtures/faces/web_face.glb",
    ]);
    let (status, face) = studio.request("GET", "/face", "");
    assert_eq!(status, 200);
    assert!(face.starts_with("glTF"));
    for extension in [
        "EXT_meshopt_compression",
        "KHR_mesh_quantization",
        "KHR_texture_basisu",
        "KHR_texture_transform",
        "extensionsRequired",
    ] {
        assert!(!face.contains(extension), "{extension} in /face");
    }
    assert!(face.contains(r#""mimeType":"image/png""#));
    assert!(face.contains(r#""baseColorTexture""#));
    assert!(face.contains(r#""mien":{"count":"#) || face.contains(r#""mien":{"offset":"#));
    assert!(face.contains(r#""targetNames""#));
}

#[test]
fn computes_frames_with_the_library_and_refuses_bad_state() {
    let studio = Studio::start(&["timelines/greeting.ron"]);
    let (status, info) = studio.request("GET", "/api/info", "");
    assert_eq!(status, 200);
    let info: serde_json::Value = serde_json::from_str(&info).unwrap();
    assert_eq!(info["timeline"]["duration_s"], 4.5);
    assert_eq!(info["timeline"]["voices"][0]["url"], "/voice/0");
    let labels: Vec<&str> = info["rule_sets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["label"].as_str().unwrap())
        .collect();
    assert_eq!(
        labels[..3],
        ["the timeline's (perceptual)", "arya2009", "perceptual"]
    );

    // The point (55, 33.3, 6.18) with the paper's rules: the jaw as `mien eval` has it.
    let arya = labels.iter().position(|l| *l == "arya2009").unwrap();
    let body = format!(r#"{{"rules":{arya},"point":[55,33.3,6.18]}}"#);
    let (status, frame) = studio.request("POST", "/api/frame", &body);
    assert_eq!(status, 200, "{frame}");
    let frame: serde_json::Value = serde_json::from_str(&frame).unwrap();
    let eval = mien(&[
        "eval",
        "--point",
        "55,33.3,6.18",
        "--rules",
        "arya2009",
        "--format",
        "json",
        "--explain",
    ]);
    let eval: serde_json::Value = serde_json::from_slice(&eval.stdout).unwrap();
    // The table's rows: what the rule set sets, an action's value or a channel's.
    let targets = frame["tracks"][0]["targets"].as_array().unwrap();
    // Table 6 has rules for eight of the paper's nine actions (none for the upper lip).
    assert_eq!(targets.len(), 8, "{targets:?}");
    for (i, name) in targets.iter().enumerate() {
        let name = name.as_str().unwrap();
        let expected = match eval["actions"].get(name) {
            Some(value) => value,
            None => &eval["channels"][name],
        };
        assert_eq!(&frame["tracks"][0]["actions"][i], expected, "{name}");
    }
    // The perceptual set's rows include the channels its rules name directly.
    let perceptual = labels.iter().position(|l| *l == "perceptual").unwrap();
    let body_perceptual = format!(r#"{{"rules":{perceptual},"point":[17.3,42.2,12.5]}}"#);
    let joy: serde_json::Value =
        serde_json::from_str(&studio.request("POST", "/api/frame", &body_perceptual).1).unwrap();
    let rows: Vec<&str> = joy["tracks"][0]["targets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_str().unwrap())
        .collect();
    for row in [
        "LowerRaiseMouthCorner",
        "LiftCheekLeft",
        "RaiseNose",
        "RaiseChin",
    ] {
        assert!(rows.contains(&row), "{row} in {rows:?}");
    }
    assert_eq!(frame["tracks"][0]["fired"], eval["fired"]);
    // Deterministic: the same state gives the same numbers.
    assert_eq!(
        studio.request("POST", "/api/frame", &body).1,
        studio.request("POST", "/api/frame", &body).1
    );

    // Dampening the speech layer's mouth narrows the opening at the same time.
    let curves = studio.request("POST", "/api/curves", r#"{"rules":0}"#).1;
    let curves: serde_json::Value = serde_json::from_str(&curves).unwrap();
    let lips = curves["LipAperture"].as_array().unwrap();
    let widest = (0..lips.len())
        .max_by(|&a, &b| {
            lips[a]
                .as_f64()
                .unwrap()
                .total_cmp(&lips[b].as_f64().unwrap())
        })
        .unwrap();
    let t = curves["times"][widest].as_f64().unwrap();
    let open = |dampening: &str| {
        let body = format!(r#"{{"rules":0,"t":{t},"dampening":[{dampening}]}}"#);
        let frame: serde_json::Value =
            serde_json::from_str(&studio.request("POST", "/api/frame", &body).1).unwrap();
        frame["LipAperture"].as_f64().unwrap()
    };
    let full = open("");
    let damped = open(
        r#"{"layer":"speech","region":"jaw","gain":0.2},{"layer":"speech","region":"lips","gain":0.2}"#,
    );
    assert!(full > 10.0 && damped < full - 5.0, "{full} → {damped}");

    for (body, says) in [
        (r#"{"rules":99}"#, "no rule set 99"),
        (r#"{"rules":0,"point":[1,2]}"#, "the request"),
        (r#"{"rules":0,"mix":{"glee":50}}"#, "glee"),
        (
            r#"{"rules":0,"dampening":[{"layer":"speech","region":"lips","gain":-1}]}"#,
            "outside 0..1",
        ),
    ] {
        let (status, text) = studio.request("POST", "/api/frame", body);
        assert_eq!(status, 400, "{body}: {text}");
        assert!(text.contains(says), "{body}: {text}");
    }
}

#[test]
fn rule_files_beside_the_timeline_join_the_picker_and_reload_when_they_change() {
    let dir = scratch("studio-reload");
    let timeline = std::fs::read_to_string(root().join("timelines/greeting.ron"))
        .unwrap()
        .replace(
            "../assets/voices/",
            &format!("{}/assets/voices/", root().display()),
        );
    std::fs::write(dir.join("greeting.ron"), timeline).unwrap();
    let rules = std::fs::read_to_string(root().join("assets/rules/arya2009.ron")).unwrap();
    std::fs::write(dir.join("study.ron"), &rules).unwrap();
    let path = dir.join("greeting.ron");
    let studio = Studio::start(&[path.to_str().unwrap()]);
    let info = || -> serde_json::Value {
        serde_json::from_str(&studio.request("GET", "/api/info", "").1).unwrap()
    };
    let first = info();
    let study = first["rule_sets"]
        .as_array()
        .unwrap()
        .iter()
        .position(|r| r["label"] == "study.ron")
        .expect("the rule file beside the timeline is offered");
    // Break the file: the picker keeps the last good set and says what is wrong.
    std::fs::write(dir.join("study.ron"), "(version: 1, oops").unwrap();
    let mut reloaded = first.clone();
    for _ in 0..100 {
        std::thread::sleep(std::time::Duration::from_millis(100));
        reloaded = info();
        if reloaded["generation"] != first["generation"] {
            break;
        }
    }
    assert_ne!(
        reloaded["generation"], first["generation"],
        "the change was seen"
    );
    let entry = reloaded["rule_sets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["label"] == "study.ron")
        .expect("still offered");
    assert!(
        entry["error"].as_str().unwrap().contains("study.ron"),
        "{entry}"
    );
    let body = format!(r#"{{"rules":{study},"point":[55,33.3,6.18]}}"#);
    assert_eq!(studio.request("POST", "/api/frame", &body).0, 200);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_exit_2_with_a_message() {
    let out = mien(&["studio", "no-such-timeline.ron"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-timeline.ron"));
    let out = mien(&["studio", "--face", "Cargo.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let out = mien(&["studio", "--listen", "not-an-address"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn rules_replace_the_timeline_s_as_play_s_do() {
    let studio = Studio::start(&["timelines/greeting.ron", "--rules", "arya2009"]);
    let info: serde_json::Value =
        serde_json::from_str(&studio.request("GET", "/api/info", "").1).unwrap();
    assert_eq!(info["rule_sets"][0]["label"], "the timeline's (arya2009)");
    let (status, frame) = studio.request("POST", "/api/frame", r#"{"rules":0,"t":2}"#);
    assert_eq!(status, 200, "{frame}");
    let frame: serde_json::Value = serde_json::from_str(&frame).unwrap();
    let play = mien(&[
        "play",
        "timelines/greeting.ron",
        "--rules",
        "arya2009",
        "--format",
        "json",
        "--fps",
        "1",
    ]);
    assert!(play.status.success());
    let play: serde_json::Value = serde_json::from_slice(&play.stdout).unwrap();
    let at_2 = &play["frames"][2];
    assert_eq!(at_2["time"], 2.0);
    assert_eq!(
        frame["LipAperture"], at_2["LipAperture"],
        "the same frame as `mien play`"
    );
    let channels = info["channels"].as_array().unwrap();
    for (i, name) in channels.iter().enumerate() {
        assert_eq!(
            frame["channels"][i],
            at_2["channels"][name.as_str().unwrap()],
            "{name}"
        );
    }
}

#[test]
fn the_live_channel_answers_each_state_in_order_as_post_does_and_only_to_the_studio_s_page() {
    use tungstenite::Message;
    use tungstenite::client::IntoClientRequest;

    let studio = Studio::start(&["timelines/greeting.ron"]);
    let connect = |origin: &str| {
        let mut request = format!("ws://{}/api/live", studio.host)
            .into_client_request()
            .unwrap();
        request
            .headers_mut()
            .insert("Origin", origin.parse().unwrap());
        let stream = std::net::TcpStream::connect(&studio.host).unwrap();
        // The socket, or the HTTP status the handshake was refused with.
        match tungstenite::client(request, stream) {
            Ok((socket, _)) => Ok(socket),
            Err(tungstenite::HandshakeError::Failure(tungstenite::Error::Http(response))) => {
                Err(response.status().as_u16())
            }
            Err(e) => panic!("the handshake failed: {e}"),
        }
    };
    let mut socket = connect(&format!("http://{}", studio.host)).expect("the page connects");
    let states = [
        r#"{"rules":0,"t":0.4}"#,
        r#"{"rules":0,"t":1.6,"point":[40,-60,10]}"#,
        r#"{"rules":0,"t":2.0,"dampening":[{"layer":"speech","region":"jaw","gain":0.2}]}"#,
    ];
    // Sent before any answer comes back: answered in the order sent.
    for state in states {
        socket.send(Message::text(state)).unwrap();
    }
    for state in states {
        let answer = socket.read().unwrap().into_text().unwrap();
        let (status, posted) = studio.request("POST", "/api/frame", state);
        assert_eq!(status, 200, "{posted}");
        assert_eq!(answer.as_str(), posted, "{state}");
    }
    socket.send(Message::text(r#"{"rules":99}"#)).unwrap();
    let answer: serde_json::Value =
        serde_json::from_str(socket.read().unwrap().into_text().unwrap().as_str()).unwrap();
    assert!(
        answer["error"].as_str().is_some_and(|e| !e.is_empty()),
        "{answer}"
    );

    // A page of another origin cannot drive the studio.
    assert_eq!(connect("http://example.com").err(), Some(403));
    // Nor can a plain request to the channel's path.
    let (status, _) = studio.request("GET", "/api/live", "");
    assert_eq!(status, 426);
}
