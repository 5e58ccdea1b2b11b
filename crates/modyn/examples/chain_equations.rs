//! Derive and print a serial chain's equations of motion: load a model file, compile it, print
//! M, C and g at a state, then the closed forms.
//!
//!     cargo run --example chain_equations [-- models/planar-2link.toml]

use modyn::dynamics::chain::{Workspace, equations_at};
use modyn::model::{ChainModel, Model};
use modyn::symbolic::{Notation, derive_chain, format_equations};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "models/planar-2link.toml".into());
    let Model::Chain(chain) = modyn::input::model::load(path.as_ref())?.0 else {
        return Err(format!("{path} is not a serial chain (kind = \"chain\")").into());
    };
    // numerically, at q = 0.3 rad for every module, q̇ = 0.5 rad/s
    let model = ChainModel::compile(&chain);
    let mut state = modyn::model::ChainState::zero(chain.dof());
    state.q.fill(0.3);
    state.qd.fill(0.5);
    let eq = equations_at(&model, &mut Workspace::new(&model), &state);
    println!("{}", modyn::report::eom::chain_text(&chain, &eq));
    // in closed form, one equation per coordinate
    let closed = derive_chain(&chain)?;
    println!("{}", format_equations(&closed, Notation::Text, false));
    Ok(())
}
