//! `modyn check MODEL [--scenario FILE]`.

use std::path::Path;

use modyn::model::Model;

pub fn run(model_path: &Path, scenario: Option<&Path>) -> anyhow::Result<()> {
    let model = super::load_model(model_path)?;
    let v = match &model {
        Model::Vehicle(v) => v,
        Model::Chain(c) => {
            let mut report = format!(
                "{}: ok — serial chain `{}`: {} module{} {} ({}), total mass {} kg, gravity {:?} m/s²\n",
                model_path.display(),
                c.name,
                c.dof(),
                if c.dof() == 1 { "" } else { "s" },
                c.kinds(),
                c.coordinate_names().join(", "),
                c.total_mass_kg(),
                c.gravity_m_s2.as_slice(),
            );
            let drives: Vec<String> =
                c.modules.iter().filter_map(|m| m.drive.map(|d| format!("{} ({})", m.name, d.name()))).collect();
            if !drives.is_empty() || c.operating_point.is_some() {
                report += &format!(
                    "  for sizing: drives {}; operating point {}\n",
                    if drives.is_empty() { "none".to_string() } else { drives.join(", ") },
                    if c.operating_point.is_some() { "given" } else { "none" }
                );
            }
            if let Some(path) = scenario {
                let sc = modyn::input::scenario::load_chain(path, c)?;
                report += &format!(
                    "{}: ok — chain scenario `{}`, {} s, rtol {:e}, atol {:e}\n",
                    path.display(),
                    sc.name,
                    sc.t_end_s,
                    sc.tolerances.rtol,
                    sc.tolerances.atol
                );
            }
            return super::emit(&report);
        }
    };
    let mut report = format!(
        "{}: ok — center-articulated vehicle `{}`: L1 = {} m, L2 = {} m, r = {} m, {} wheels per module, wheel energy \"{}\"\n",
        model_path.display(),
        v.name,
        v.l1(),
        v.l2(),
        v.wheels.radius_m,
        v.wheels.count_per_module,
        v.wheel_energy.key(),
    );
    if v.wall_press.is_some() || v.traction.is_some() {
        let given = |b: bool| if b { "given" } else { "none" };
        report += &format!(
            "  for traction and sizing: [wall_press] {}, [traction] {}\n",
            given(v.wall_press.is_some()),
            given(v.traction.is_some())
        );
    }
    if let Some(path) = scenario {
        let s = modyn::input::scenario::load(path, v)?;
        report += &format!(
            "{}: ok — scenario `{}`, {} s, rtol {:e}, atol {:e}\n",
            path.display(),
            s.name,
            s.t_end_s,
            s.tolerances.rtol,
            s.tolerances.atol
        );
    }
    super::emit(&report)
}
