//! `modyn check MODEL [--scenario FILE] [--format text|json]`, `modyn check --catalogue FILE`.

use std::path::PathBuf;

use super::TextOrJson;
use modyn::model::Model;
use modyn::report::check::{ScenarioSummary, catalogue_text, model_text};

/// The flags of `modyn check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML).
    #[arg(required_unless_present = "catalogue")]
    pub model: Option<PathBuf>,
    /// Also validate this scenario file against the model.
    #[arg(long, requires = "model")]
    pub scenario: Option<PathBuf>,
    /// Validate a motor catalogue (the format of catalogues/motors.toml) and list the figures of
    /// each motor that disagree with each other.
    #[arg(long)]
    pub catalogue: Option<PathBuf>,
    /// Output format of errors (the report of a valid file is text).
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    let mut report = String::new();
    if let Some(path) = &a.model {
        let model = super::load_model(path)?;
        let mut climb = None;
        let (chain_scenario, vehicle_scenario) = match (&a.scenario, &model) {
            (Some(s), Model::Chain(c)) => (Some(modyn::input::scenario::load_chain(s, c)?), None),
            (Some(s), Model::Vehicle(v)) => {
                let source = modyn::input::SourceFile::load(s)?;
                if modyn::input::climb_scenario::is_climb(&source.text) {
                    climb = Some(modyn::input::climb_scenario::parse(&source, v)?);
                    (None, None)
                } else {
                    (None, Some(modyn::input::scenario::load(s, v)?))
                }
            }
            (None, _) => (None, None),
        };
        let summary = |kind, name, t_end_s, tolerances| ScenarioSummary {
            path: a.scenario.as_deref().expect("loaded from it"),
            kind,
            name,
            t_end_s,
            tolerances,
        };
        let scenario = match (&chain_scenario, &vehicle_scenario) {
            (Some(s), _) => Some(summary("chain scenario", &s.name, s.t_end_s, s.tolerances)),
            (_, Some(s)) => Some(summary("scenario", &s.name, s.t_end_s, s.tolerances)),
            _ => climb.as_ref().map(|s| summary("climb scenario", &s.name, s.t_end_s, s.tolerances)),
        };
        report += &model_text(path, &model, scenario);
    }
    if let Some(path) = &a.catalogue {
        let catalogue = modyn::input::catalogue::load(path)?;
        for w in catalogue.consistency_warnings() {
            eprintln!("warning: {}: {w}", path.display());
        }
        report += &catalogue_text(path, &catalogue);
    }
    super::emit(&report)
}
