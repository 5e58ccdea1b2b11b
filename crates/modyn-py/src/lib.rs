//! `modyn._modyn`: the Python extension module of the `modyn` package (pyo3, abi3 for CPython
//! ≥ 3.10). It wraps the library's functions and never re-implements them: a model is loaded by
//! `modyn::input::model::load`, compiled once (`ChainModel::compile`), and every call runs the
//! library's RNEA, CRBA, Coriolis and forward dynamics on a workspace. Batched calls release the
//! GIL and run rows in parallel (rayon), one workspace per worker.
//!
//! Errors: a bad model file raises `modyn.InputError` (a `ValueError`) whose attributes `file`,
//! `line`, `column`, `key`, `value` and `message` are the CLI's; a wrong array shape raises
//! `ValueError` naming the argument and the expected length.

use numpy::{
    AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike1, PyArrayLike2, PyArrayMethods, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;

use modyn::dynamics::chain::{Workspace, bias, coriolis_matrix, crba, forward, gravity, rnea};
use modyn::input::{InputError, LoadError};
use modyn::model::Model;

pyo3::create_exception!(
    modyn,
    ModynInputError,
    PyValueError,
    "A model file modyn refuses: `file`, `line`, `column`, `key`, `value`, `message` say where and why."
);

/// The Python exception for a load error, with the CLI's fields as attributes.
fn load_error(py: Python<'_>, e: LoadError) -> PyErr {
    let err = PyErr::new::<ModynInputError, _>(e.to_string());
    let fields: Option<&InputError> = match &e {
        LoadError::Invalid(i) => Some(i),
        _ => None,
    };
    let value = err.value(py);
    let set = |name: &str, v: Py<PyAny>| {
        let _ = value.setattr(name, v);
    };
    match fields {
        Some(i) => {
            set("file", i.location.file.display().to_string().into_pyobject(py).unwrap().into_any().unbind());
            set("line", i.location.line.into_pyobject(py).unwrap().into_any().unbind());
            set("column", i.location.column.into_pyobject(py).unwrap().into_any().unbind());
            set("key", i.key.clone().into_pyobject(py).unwrap().into_any().unbind());
            set("value", i.value.clone().into_pyobject(py).unwrap().into_any().unbind());
            set("message", i.message.clone().into_pyobject(py).unwrap().into_any().unbind());
        }
        None => set("message", e.to_string().into_pyobject(py).unwrap().into_any().unbind()),
    }
    err
}

/// `m` as an (n, n) numpy array, row by row.
fn matrix<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = m.row_iter().map(|r| r.iter().copied().collect()).collect();
    Ok(PyArray2::from_vec2(py, &rows)?)
}

/// A serial chain, compiled once: its dynamics on numpy arrays.
#[pyclass(module = "modyn", name = "ChainModel", frozen)]
struct PyChainModel {
    model: modyn::model::ChainModel,
    /// The single-state calls' workspace, reused: a fresh one per call cost 0.43 µs of a
    /// 1.44 µs call (1444 → 1007 ns, bench/python_calls.py). The batch makes its own, one per worker.
    workspace: std::sync::Mutex<Workspace>,
    name: String,
    coordinates: Vec<String>,
}

impl PyChainModel {
    /// The reused workspace (a poisoned lock only means an earlier call panicked mid-way; the
    /// workspace holds no state between calls, so it is taken as it is).
    fn workspace(&self) -> std::sync::MutexGuard<'_, Workspace> {
        self.workspace.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn check(&self, what: &str, x: &[f64]) -> PyResult<()> {
        let n = self.model.dof();
        if x.len() != n {
            return Err(PyValueError::new_err(format!(
                "{what}: expected {n} values (one per coordinate of `{}`: {}), got {}",
                self.name,
                self.coordinates.join(", "),
                x.len()
            )));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!("{what}[{k}] = {}: expected a finite number", x[k])));
        }
        Ok(())
    }

    fn rows<'a>(&self, what: &str, a: &'a PyArrayLike2<'_, f64, AllowTypeChange>) -> PyResult<(usize, &'a [f64])> {
        let shape = a.shape();
        let n = self.model.dof();
        if shape[1] != n {
            return Err(PyValueError::new_err(format!(
                "{what}: expected an (N, {n}) array (one row per state of `{}`), got {:?}",
                self.name, shape
            )));
        }
        let slice =
            a.as_slice().map_err(|_| PyValueError::new_err(format!("{what}: expected a C-contiguous array")))?;
        if let Some(k) = slice.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "{what}[{}, {}] = {}: expected a finite number",
                k / n,
                k % n,
                slice[k]
            )));
        }
        Ok((shape[0], slice))
    }
}

#[pymethods]
impl PyChainModel {
    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Number of coordinates n.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// The coordinates' names, base first.
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.coordinates.clone()
    }

    /// M(q): the joint-space mass matrix (CRBA), an (n, n) array.
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = q.as_slice()?;
        self.check("q", q)?;
        let mut ws = self.workspace();
        let m = crba(&self.model, &mut ws, q);
        matrix(py, m)
    }

    /// C(q, q̇): the Coriolis matrix with C q̇ the velocity terms and Ṁ − 2C skew, (n, n).
    fn coriolis_matrix<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
        qd: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (q, qd) = (q.as_slice()?, qd.as_slice()?);
        self.check("q", q)?;
        self.check("qd", qd)?;
        let mut ws = self.workspace();
        let c = coriolis_matrix(&self.model, &mut ws, q, qd);
        matrix(py, c)
    }

    /// g(q): the generalized gravity forces, (n,).
    fn gravity<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = q.as_slice()?;
        self.check("q", q)?;
        let mut ws = self.workspace();
        Ok(gravity(&self.model, &mut ws, q).as_slice().to_vec().into_pyarray(py))
    }

    /// C(q, q̇) q̇ + g(q): the bias forces (RNEA at q̈ = 0), (n,).
    fn bias<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
        qd: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, qd) = (q.as_slice()?, qd.as_slice()?);
        self.check("q", q)?;
        self.check("qd", qd)?;
        let mut ws = self.workspace();
        Ok(bias(&self.model, &mut ws, q, qd).as_slice().to_vec().into_pyarray(py))
    }

    /// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (RNEA), (n,).
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
        qd: PyArrayLike1<'py, f64, AllowTypeChange>,
        qdd: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, qd, qdd) = (q.as_slice()?, qd.as_slice()?, qdd.as_slice()?);
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let mut ws = self.workspace();
        Ok(rnea(&self.model, &mut ws, q, qd, qdd).as_slice().to_vec().into_pyarray(py))
    }

    /// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)), (n,).
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
        qd: PyArrayLike1<'py, f64, AllowTypeChange>,
        tau: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, qd, tau) = (q.as_slice()?, qd.as_slice()?, tau.as_slice()?);
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("tau", tau)?;
        let mut ws = self.workspace();
        let qdd = forward(&self.model, &mut ws, q, qd, tau).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(qdd.as_slice().to_vec().into_pyarray(py))
    }

    /// RNEA over N states at once: (N, n) arrays of q, q̇, q̈ in, (N, n) τ out. Releases the
    /// GIL; rows run in parallel, one workspace per worker.
    fn inverse_dynamics_batch<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike2<'py, f64, AllowTypeChange>,
        qd: PyArrayLike2<'py, f64, AllowTypeChange>,
        qdd: PyArrayLike2<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (rows, q) = self.rows("q", &q)?;
        let (rows_qd, qd) = self.rows("qd", &qd)?;
        let (rows_qdd, qdd) = self.rows("qdd", &qdd)?;
        if rows_qd != rows || rows_qdd != rows {
            return Err(PyValueError::new_err(format!(
                "q, qd and qdd must have as many rows: {rows}, {rows_qd}, {rows_qdd}"
            )));
        }
        let n = self.model.dof();
        let model = &self.model;
        let out: Vec<f64> = py.detach(|| {
            let mut out = vec![0.0; rows * n];
            out.par_chunks_mut(n.max(1)).enumerate().for_each_init(
                || Workspace::new(model),
                |ws, (k, tau)| {
                    let s = k * n..(k + 1) * n;
                    tau.copy_from_slice(rnea(model, ws, &q[s.clone()], &qd[s.clone()], &qdd[s]).as_slice());
                },
            );
            out
        });
        out.into_pyarray(py).reshape([rows, n])
    }
}

/// Loads a model file (TOML) and compiles it: a serial chain gives a `ChainModel`.
///
/// Raises `modyn.InputError` (file, line, key, value, message) for a file modyn refuses, and
/// `TypeError` for a vehicle model (its dynamics are not wrapped yet).
#[pyfunction]
fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<PyChainModel> {
    let (model, _warnings) = modyn::input::model::load(&path).map_err(|e| load_error(py, e))?;
    match model {
        Model::Chain(chain) => {
            let model = modyn::model::ChainModel::compile(&chain);
            Ok(PyChainModel {
                workspace: std::sync::Mutex::new(Workspace::new(&model)),
                model,
                name: chain.name.clone(),
                coordinates: chain.coordinate_names().iter().map(|s| s.to_string()).collect(),
            })
        }
        Model::Vehicle(v) => Err(PyTypeError::new_err(format!(
            "{}: `{}` is a center-articulated vehicle; modyn's Python package wraps serial chains so far",
            path.display(),
            v.name
        ))),
    }
}

#[pymodule]
fn _modyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyChainModel>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add("InputError", m.py().get_type::<ModynInputError>())?;
    Ok(())
}
