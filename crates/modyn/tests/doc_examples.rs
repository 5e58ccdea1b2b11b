//! Every TOML example in docs/model-format.md is read by the loader it documents, so that the
//! format's reference cannot drift from what modyn accepts (a review once found its task
//! example refused as written).

use modyn::input::SourceFile;
use modyn::input::builtin;
use modyn::model::{Chain, Model, Vehicle};

const DOC: &str = include_str!("../../../docs/model-format.md");

/// The ```toml blocks of the document, in order.
fn toml_blocks() -> Vec<&'static str> {
    DOC.split("```toml\n").skip(1).map(|rest| rest.split("```").next().expect("a closing fence")).collect()
}

fn source(name: &str, text: &str) -> SourceFile {
    SourceFile::from_text(format!("docs/model-format.md ({name})"), text)
}

fn vehicle(name: &str, text: &str) -> Vehicle {
    match modyn::input::model::parse(&source(name, text)).unwrap_or_else(|e| panic!("{e}")).0 {
        Model::Vehicle(v) => v,
        Model::Chain(_) => panic!("{name} is a vehicle"),
    }
}

fn chain(name: &str, text: &str) -> Chain {
    match modyn::input::model::parse(&source(name, text)).unwrap_or_else(|e| panic!("{e}")).0 {
        Model::Chain(c) => c,
        Model::Vehicle(_) => panic!("{name} is a chain"),
    }
}

#[test]
fn every_toml_example_in_the_format_reference_is_accepted() {
    let blocks = toml_blocks();
    let find = |marker: &str| -> &str {
        let found: Vec<_> = blocks.iter().filter(|b| b.contains(marker)).collect();
        assert_eq!(found.len(), 1, "exactly one example contains {marker:?}");
        found[0]
    };
    let demining_text = builtin::CHAINS.iter().find(|(n, _)| *n == "trttr-demining.toml").expect("shipped").1;
    let demining = chain("trttr-demining", demining_text);
    let mut read = 0;

    // the vehicle, then with its traction tables
    let vehicle_text = find("kind = \"center-articulated\"");
    let v = vehicle("vehicle", vehicle_text);
    let traction = find("[wall_press]");
    let with_traction = vehicle("vehicle with traction", &format!("{vehicle_text}\n{traction}"));
    assert!(with_traction.wall_press.is_some() && with_traction.traction.is_some());
    assert!(with_traction.press_design.is_some(), "the [press_design] example sits with [wall_press]");
    let joint = find("[joint]");
    assert!(vehicle("vehicle with a joint", &format!("{vehicle_text}\n{joint}")).joint.is_some());
    read += 3;

    // the chain, then each drive table on a module of the kind it is for
    let chain_text = find("kind = \"chain\"");
    chain("chain", chain_text);
    let drives = find("[modules.drive]");
    for part in drives.split("[modules.drive]").skip(1) {
        let module = if part.contains("ball-screw") {
            chain_text.to_string()
        } else {
            // a rotation's travel is in degrees
            chain_text.replace("kind = \"translation\"", "kind = \"rotation\"").replace("travel_m =", "travel_deg =")
        };
        let c = chain("drive", &format!("{module}\n[modules.drive]{part}"));
        assert!(c.modules[0].drive.is_some(), "{part}");
    }
    read += 2;

    // the operating point, in place of the shipped model's own
    let op = find("[operating_point]\n");
    let (head, _) = demining_text.split_once("[operating_point]").expect("the shipped model has one");
    assert!(chain("operating point", &format!("{head}{op}")).operating_point.is_some());
    read += 1;

    let catalogue = find("[[motor]]");
    modyn::input::catalogue::parse(&source("catalogue", catalogue)).unwrap_or_else(|e| panic!("{e}"));
    let scenario = find("[solver]\nt_end_s");
    modyn::input::scenario::parse(&source("scenario", scenario), &v).unwrap_or_else(|e| panic!("{e}"));
    let chain_scenario = find("[initial.position]");
    modyn::input::scenario::parse_chain(&source("chain scenario", chain_scenario), &demining)
        .unwrap_or_else(|e| panic!("{e}"));
    let task = find("[[motions]]");
    modyn::input::task::parse(&source("task", task), &demining).unwrap_or_else(|e| panic!("{e}"));
    read += 4;

    let climb = find("[pipe]");
    modyn::input::climb_scenario::parse(&source("climb scenario", climb), &with_traction)
        .unwrap_or_else(|e| panic!("{e}"));
    read += 1;

    assert_eq!(read, blocks.len(), "every example is read by a test above; a new one needs its loader here");
}
