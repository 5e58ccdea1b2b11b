//! The coefficient tables of the integration methods, as [`Tableau`]s of the generic
//! [`RungeKutta`](super::RungeKutta).

use super::runge_kutta::{ErrorEstimate, RungeKutta, Tableau};
use super::step_control::Control;

/// Dormand–Prince 5(4) with its 4th-order continuous extension and the step-size controller of
/// Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I* (2nd ed., 1993),
/// sections II.4-II.6, and their code DOPRI5: the method of MATLAB's ode45 and SciPy's RK45.
/// Seven stages, FSAL: six new evaluations per step.
#[derive(Debug, Clone, Copy)]
pub struct DormandPrince54;

/// Dormand–Prince 5(4) ([`DormandPrince54`]).
pub type Dopri5 = RungeKutta<DormandPrince54, 7, 1>;
/// Dormand–Prince 8(5,3) ([`DormandPrince853`]).
pub type Dop853 = RungeKutta<DormandPrince853, 16, 4>;

mod dopri5 {
    // Butcher tableau (Hairer & Wanner, Table II.5.2)
    pub(super) const C2: f64 = 1.0 / 5.0;
    pub(super) const C3: f64 = 3.0 / 10.0;
    pub(super) const C4: f64 = 4.0 / 5.0;
    pub(super) const C5: f64 = 8.0 / 9.0;
    pub(super) const A21: f64 = 1.0 / 5.0;
    pub(super) const A31: f64 = 3.0 / 40.0;
    pub(super) const A32: f64 = 9.0 / 40.0;
    pub(super) const A41: f64 = 44.0 / 45.0;
    pub(super) const A42: f64 = -56.0 / 15.0;
    pub(super) const A43: f64 = 32.0 / 9.0;
    pub(super) const A51: f64 = 19372.0 / 6561.0;
    pub(super) const A52: f64 = -25360.0 / 2187.0;
    pub(super) const A53: f64 = 64448.0 / 6561.0;
    pub(super) const A54: f64 = -212.0 / 729.0;
    pub(super) const A61: f64 = 9017.0 / 3168.0;
    pub(super) const A62: f64 = -355.0 / 33.0;
    pub(super) const A63: f64 = 46732.0 / 5247.0;
    pub(super) const A64: f64 = 49.0 / 176.0;
    pub(super) const A65: f64 = -5103.0 / 18656.0;
    pub(super) const A71: f64 = 35.0 / 384.0;
    pub(super) const A73: f64 = 500.0 / 1113.0;
    pub(super) const A74: f64 = 125.0 / 192.0;
    pub(super) const A75: f64 = -2187.0 / 6784.0;
    pub(super) const A76: f64 = 11.0 / 84.0;
    // error estimate: y5 − y4 = h Σ E_i k_i
    pub(super) const E1: f64 = 71.0 / 57600.0;
    pub(super) const E3: f64 = -71.0 / 16695.0;
    pub(super) const E4: f64 = 71.0 / 1920.0;
    pub(super) const E5: f64 = -17253.0 / 339200.0;
    pub(super) const E6: f64 = 22.0 / 525.0;
    pub(super) const E7: f64 = -1.0 / 40.0;
    // dense output (Hairer's DOPRI5, subroutine CONTD5)
    pub(super) const D1: f64 = -12715105075.0 / 11282082432.0;
    pub(super) const D3: f64 = 87487479700.0 / 32700410799.0;
    pub(super) const D4: f64 = -10690763975.0 / 1880347072.0;
    pub(super) const D5: f64 = 701980252875.0 / 199316789632.0;
    pub(super) const D6: f64 = -1453857185.0 / 822651844.0;
    pub(super) const D7: f64 = 69997945.0 / 29380423.0;
}

impl Tableau<7, 1> for DormandPrince54 {
    const ORDER: u32 = 5;
    const STEP_STAGES: usize = 7;
    const FSAL: usize = 6;
    const C: [f64; 7] = [0.0, dopri5::C2, dopri5::C3, dopri5::C4, dopri5::C5, 1.0, 1.0];
    #[rustfmt::skip]
    const A: [[f64; 7]; 7] = [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dopri5::A21, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dopri5::A31, dopri5::A32, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dopri5::A41, dopri5::A42, dopri5::A43, 0.0, 0.0, 0.0, 0.0],
        [dopri5::A51, dopri5::A52, dopri5::A53, dopri5::A54, 0.0, 0.0, 0.0],
        [dopri5::A61, dopri5::A62, dopri5::A63, dopri5::A64, dopri5::A65, 0.0, 0.0],
        [dopri5::A71, 0.0, dopri5::A73, dopri5::A74, dopri5::A75, dopri5::A76, 0.0],
    ];
    const B: [f64; 7] = [dopri5::A71, 0.0, dopri5::A73, dopri5::A74, dopri5::A75, dopri5::A76, 0.0];
    const ERROR: ErrorEstimate<7> =
        ErrorEstimate::Embedded([dopri5::E1, 0.0, dopri5::E3, dopri5::E4, dopri5::E5, dopri5::E6, dopri5::E7]);
    const DENSE_ROWS: [[f64; 7]; 1] = [[dopri5::D1, 0.0, dopri5::D3, dopri5::D4, dopri5::D5, dopri5::D6, dopri5::D7]];
    // DOPRI5's defaults: β = 0.04, expo = 1/5 − 0.75 β
    const CONTROL: Control = Control { expo: 0.2 - 0.04 * 0.75, beta: 0.04, safety: 0.9, fac_min: 0.2, fac_max: 10.0 };
}

/// Dormand–Prince 8(5,3), DOP853: order 8 with embedded 5th- and 3rd-order error estimators
/// and a 7th-order continuous extension (Hairer, Nørsett & Wanner, *Solving Ordinary
/// Differential Equations I*, 2nd ed., 1993: the method in section II.5, its dense output in
/// II.6, the "stretched" error estimator in II.10; their code DOP853, also SciPy's DOP853).
/// Twelve stages per attempt (eleven new ones, FSAL) and three more per accepted step for the
/// dense output: it pays off over Dormand–Prince 5(4) at tight tolerances on smooth problems.
#[derive(Debug, Clone, Copy)]
pub struct DormandPrince853;

/// The DOP853 coefficients as published in Hairer's `dop853.f` (subroutine DP86CO, METH = 1),
/// digit for digit; SciPy's `scipy/integrate/_ivp/dop853_coefficients.py` has the same values.
/// Names are `A{i}_{j}` for a_ij and `D{r}_{j}` for the weight of stage j in rcont_r. Stage 13 is
/// f(t + h, y1), the next step's first stage.
#[allow(clippy::excessive_precision)]
mod dop853 {
    // nodes c_i (c_1 = 0, c_12 = c_13 = 1)
    pub(super) const C2: f64 = 0.526001519587677318785587544488e-1;
    pub(super) const C3: f64 = 0.789002279381515978178381316732e-1;
    pub(super) const C4: f64 = 0.118350341907227396726757197510;
    pub(super) const C5: f64 = 0.281649658092772603273242802490;
    pub(super) const C6: f64 = 0.333333333333333333333333333333;
    pub(super) const C7: f64 = 0.25;
    pub(super) const C8: f64 = 0.307692307692307692307692307692;
    pub(super) const C9: f64 = 0.651282051282051282051282051282;
    pub(super) const C10: f64 = 0.6;
    pub(super) const C11: f64 = 0.857142857142857142857142857142;
    pub(super) const C14: f64 = 0.1;
    pub(super) const C15: f64 = 0.2;
    pub(super) const C16: f64 = 0.777777777777777777777777777778;
    // stages 2-12: a_ij
    pub(super) const A2_1: f64 = 5.26001519587677318785587544488e-2;
    pub(super) const A3_1: f64 = 1.97250569845378994544595329183e-2;
    pub(super) const A3_2: f64 = 5.91751709536136983633785987549e-2;
    pub(super) const A4_1: f64 = 2.95875854768068491816892993775e-2;
    pub(super) const A4_3: f64 = 8.87627564304205475450678981324e-2;
    pub(super) const A5_1: f64 = 2.41365134159266685502369798665e-1;
    pub(super) const A5_3: f64 = -8.84549479328286085344864962717e-1;
    pub(super) const A5_4: f64 = 9.24834003261792003115737966543e-1;
    pub(super) const A6_1: f64 = 3.7037037037037037037037037037e-2;
    pub(super) const A6_4: f64 = 1.70828608729473871279604482173e-1;
    pub(super) const A6_5: f64 = 1.25467687566822425016691814123e-1;
    pub(super) const A7_1: f64 = 3.7109375e-2;
    pub(super) const A7_4: f64 = 1.70252211019544039314978060272e-1;
    pub(super) const A7_5: f64 = 6.02165389804559606850219397283e-2;
    pub(super) const A7_6: f64 = -1.7578125e-2;
    pub(super) const A8_1: f64 = 3.70920001185047927108779319836e-2;
    pub(super) const A8_4: f64 = 1.70383925712239993810214054705e-1;
    pub(super) const A8_5: f64 = 1.07262030446373284651809199168e-1;
    pub(super) const A8_6: f64 = -1.53194377486244017527936158236e-2;
    pub(super) const A8_7: f64 = 8.27378916381402288758473766002e-3;
    pub(super) const A9_1: f64 = 6.24110958716075717114429577812e-1;
    pub(super) const A9_4: f64 = -3.36089262944694129406857109825;
    pub(super) const A9_5: f64 = -8.68219346841726006818189891453e-1;
    pub(super) const A9_6: f64 = 2.75920996994467083049415600797e1;
    pub(super) const A9_7: f64 = 2.01540675504778934086186788979e1;
    pub(super) const A9_8: f64 = -4.34898841810699588477366255144e1;
    pub(super) const A10_1: f64 = 4.77662536438264365890433908527e-1;
    pub(super) const A10_4: f64 = -2.48811461997166764192642586468;
    pub(super) const A10_5: f64 = -5.90290826836842996371446475743e-1;
    pub(super) const A10_6: f64 = 2.12300514481811942347288949897e1;
    pub(super) const A10_7: f64 = 1.52792336328824235832596922938e1;
    pub(super) const A10_8: f64 = -3.32882109689848629194453265587e1;
    pub(super) const A10_9: f64 = -2.03312017085086261358222928593e-2;
    pub(super) const A11_1: f64 = -9.3714243008598732571704021658e-1;
    pub(super) const A11_4: f64 = 5.18637242884406370830023853209;
    pub(super) const A11_5: f64 = 1.09143734899672957818500254654;
    pub(super) const A11_6: f64 = -8.14978701074692612513997267357;
    pub(super) const A11_7: f64 = -1.85200656599969598641566180701e1;
    pub(super) const A11_8: f64 = 2.27394870993505042818970056734e1;
    pub(super) const A11_9: f64 = 2.49360555267965238987089396762;
    pub(super) const A11_10: f64 = -3.0467644718982195003823669022;
    pub(super) const A12_1: f64 = 2.27331014751653820792359768449;
    pub(super) const A12_4: f64 = -1.05344954667372501984066689879e1;
    pub(super) const A12_5: f64 = -2.00087205822486249909675718444;
    pub(super) const A12_6: f64 = -1.79589318631187989172765950534e1;
    pub(super) const A12_7: f64 = 2.79488845294199600508499808837e1;
    pub(super) const A12_8: f64 = -2.85899827713502369474065508674;
    pub(super) const A12_9: f64 = -8.87285693353062954433549289258;
    pub(super) const A12_10: f64 = 1.23605671757943030647266201528e1;
    pub(super) const A12_11: f64 = 6.43392746015763530355970484046e-1;
    // 8th-order weights b_i (also stage 13's a_13,j: FSAL)
    pub(super) const B1: f64 = 5.42937341165687622380535766363e-2;
    pub(super) const B6: f64 = 4.45031289275240888144113950566;
    pub(super) const B7: f64 = 1.89151789931450038304281599044;
    pub(super) const B8: f64 = -5.8012039600105847814672114227;
    pub(super) const B9: f64 = 3.1116436695781989440891606237e-1;
    pub(super) const B10: f64 = -1.52160949662516078556178806805e-1;
    pub(super) const B11: f64 = 2.01365400804030348374776537501e-1;
    pub(super) const B12: f64 = 4.47106157277725905176885569043e-2;
    // 3rd-order error estimate: y8 − y3 = h (Σ b_i k_i − BHH1 k_1 − BHH2 k_9 − BHH3 k_12)
    pub(super) const BHH1: f64 = 0.244094488188976377952755905512;
    pub(super) const BHH2: f64 = 0.733846688281611857341361741547;
    pub(super) const BHH3: f64 = 0.220588235294117647058823529412e-1;
    // 5th-order error estimate: y8 − y5 = h Σ ER_i k_i
    pub(super) const ER1: f64 = 0.1312004499419488073250102996e-1;
    pub(super) const ER6: f64 = -0.1225156446376204440720569753e1;
    pub(super) const ER7: f64 = -0.4957589496572501915214079952;
    pub(super) const ER8: f64 = 0.1664377182454986536961530415e1;
    pub(super) const ER9: f64 = -0.3503288487499736816886487290;
    pub(super) const ER10: f64 = 0.3341791187130174790297318841;
    pub(super) const ER11: f64 = 0.8192320648511571246570742613e-1;
    pub(super) const ER12: f64 = -0.2235530786388629525884427845e-1;
    // dense output: stages 14-16 of the continuous extension
    pub(super) const A14_1: f64 = 5.61675022830479523392909219681e-2;
    pub(super) const A14_7: f64 = 2.53500210216624811088794765333e-1;
    pub(super) const A14_8: f64 = -2.46239037470802489917441475441e-1;
    pub(super) const A14_9: f64 = -1.24191423263816360469010140626e-1;
    pub(super) const A14_10: f64 = 1.5329179827876569731206322685e-1;
    pub(super) const A14_11: f64 = 8.20105229563468988491666602057e-3;
    pub(super) const A14_12: f64 = 7.56789766054569976138603589584e-3;
    pub(super) const A14_13: f64 = -8.298e-3;
    pub(super) const A15_1: f64 = 3.18346481635021405060768473261e-2;
    pub(super) const A15_6: f64 = 2.83009096723667755288322961402e-2;
    pub(super) const A15_7: f64 = 5.35419883074385676223797384372e-2;
    pub(super) const A15_8: f64 = -5.49237485713909884646569340306e-2;
    pub(super) const A15_11: f64 = -1.08347328697249322858509316994e-4;
    pub(super) const A15_12: f64 = 3.82571090835658412954920192323e-4;
    pub(super) const A15_13: f64 = -3.40465008687404560802977114492e-4;
    pub(super) const A15_14: f64 = 1.41312443674632500278074618366e-1;
    pub(super) const A16_1: f64 = -4.28896301583791923408573538692e-1;
    pub(super) const A16_6: f64 = -4.69762141536116384314449447206;
    pub(super) const A16_7: f64 = 7.68342119606259904184240953878;
    pub(super) const A16_8: f64 = 4.06898981839711007970213554331;
    pub(super) const A16_9: f64 = 3.56727187455281109270669543021e-1;
    pub(super) const A16_13: f64 = -1.39902416515901462129418009734e-3;
    pub(super) const A16_14: f64 = 2.9475147891527723389556272149;
    pub(super) const A16_15: f64 = -9.15095847217987001081870187138;
    // dense output: rcont_4..rcont_7 = h Σ D_{4..7},j k_j
    pub(super) const D4_1: f64 = -0.84289382761090128651353491142e1;
    pub(super) const D4_6: f64 = 0.56671495351937776962531783590;
    pub(super) const D4_7: f64 = -0.30689499459498916912797304727e1;
    pub(super) const D4_8: f64 = 0.23846676565120698287728149680e1;
    pub(super) const D4_9: f64 = 0.21170345824450282767155149946e1;
    pub(super) const D4_10: f64 = -0.87139158377797299206789907490;
    pub(super) const D4_11: f64 = 0.22404374302607882758541771650e1;
    pub(super) const D4_12: f64 = 0.63157877876946881815570249290;
    pub(super) const D4_13: f64 = -0.88990336451333310820698117400e-1;
    pub(super) const D4_14: f64 = 0.18148505520854727256656404962e2;
    pub(super) const D4_15: f64 = -0.91946323924783554000451984436e1;
    pub(super) const D4_16: f64 = -0.44360363875948939664310572000e1;
    pub(super) const D5_1: f64 = 0.10427508642579134603413151009e2;
    pub(super) const D5_6: f64 = 0.24228349177525818288430175319e3;
    pub(super) const D5_7: f64 = 0.16520045171727028198505394887e3;
    pub(super) const D5_8: f64 = -0.37454675472269020279518312152e3;
    pub(super) const D5_9: f64 = -0.22113666853125306036270938578e2;
    pub(super) const D5_10: f64 = 0.77334326684722638389603898808e1;
    pub(super) const D5_11: f64 = -0.30674084731089398182061213626e2;
    pub(super) const D5_12: f64 = -0.93321305264302278729567221706e1;
    pub(super) const D5_13: f64 = 0.15697238121770843886131091075e2;
    pub(super) const D5_14: f64 = -0.31139403219565177677282850411e2;
    pub(super) const D5_15: f64 = -0.93529243588444783865713862664e1;
    pub(super) const D5_16: f64 = 0.35816841486394083752465898540e2;
    pub(super) const D6_1: f64 = 0.19985053242002433820987653617e2;
    pub(super) const D6_6: f64 = -0.38703730874935176555105901742e3;
    pub(super) const D6_7: f64 = -0.18917813819516756882830838328e3;
    pub(super) const D6_8: f64 = 0.52780815920542364900561016686e3;
    pub(super) const D6_9: f64 = -0.11573902539959630126141871134e2;
    pub(super) const D6_10: f64 = 0.68812326946963000169666922661e1;
    pub(super) const D6_11: f64 = -0.10006050966910838403183860980e1;
    pub(super) const D6_12: f64 = 0.77771377980534432092869265740;
    pub(super) const D6_13: f64 = -0.27782057523535084065932004339e1;
    pub(super) const D6_14: f64 = -0.60196695231264120758267380846e2;
    pub(super) const D6_15: f64 = 0.84320405506677161018159903784e2;
    pub(super) const D6_16: f64 = 0.11992291136182789328035130030e2;
    pub(super) const D7_1: f64 = -0.25693933462703749003312586129e2;
    pub(super) const D7_6: f64 = -0.15418974869023643374053993627e3;
    pub(super) const D7_7: f64 = -0.23152937917604549567536039109e3;
    pub(super) const D7_8: f64 = 0.35763911791061412378285349910e3;
    pub(super) const D7_9: f64 = 0.93405324183624310003907691704e2;
    pub(super) const D7_10: f64 = -0.37458323136451633156875139351e2;
    pub(super) const D7_11: f64 = 0.10409964950896230045147246184e3;
    pub(super) const D7_12: f64 = 0.29840293426660503123344363579e2;
    pub(super) const D7_13: f64 = -0.43533456590011143754432175058e2;
    pub(super) const D7_14: f64 = 0.96324553959188282948394950600e2;
    pub(super) const D7_15: f64 = -0.39177261675615439165231486172e2;
    pub(super) const D7_16: f64 = -0.14972683625798562581422125276e3;
}

impl Tableau<16, 4> for DormandPrince853 {
    const ORDER: u32 = 8;
    const STEP_STAGES: usize = 12;
    const FSAL: usize = 12;
    #[rustfmt::skip]
    const C: [f64; 16] = [0.0, dop853::C2, dop853::C3, dop853::C4, dop853::C5, dop853::C6, dop853::C7, dop853::C8, dop853::C9, dop853::C10, dop853::C11, 1.0, 1.0, dop853::C14, dop853::C15, dop853::C16];
    #[rustfmt::skip]
    const A: [[f64; 16]; 16] = [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A2_1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A3_1, dop853::A3_2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A4_1, 0.0, dop853::A4_3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A5_1, 0.0, dop853::A5_3, dop853::A5_4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A6_1, 0.0, 0.0, dop853::A6_4, dop853::A6_5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A7_1, 0.0, 0.0, dop853::A7_4, dop853::A7_5, dop853::A7_6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A8_1, 0.0, 0.0, dop853::A8_4, dop853::A8_5, dop853::A8_6, dop853::A8_7, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A9_1, 0.0, 0.0, dop853::A9_4, dop853::A9_5, dop853::A9_6, dop853::A9_7, dop853::A9_8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A10_1, 0.0, 0.0, dop853::A10_4, dop853::A10_5, dop853::A10_6, dop853::A10_7, dop853::A10_8, dop853::A10_9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A11_1, 0.0, 0.0, dop853::A11_4, dop853::A11_5, dop853::A11_6, dop853::A11_7, dop853::A11_8, dop853::A11_9, dop853::A11_10, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A12_1, 0.0, 0.0, dop853::A12_4, dop853::A12_5, dop853::A12_6, dop853::A12_7, dop853::A12_8, dop853::A12_9, dop853::A12_10, dop853::A12_11, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [dop853::A14_1, 0.0, 0.0, 0.0, 0.0, 0.0, dop853::A14_7, dop853::A14_8, dop853::A14_9, dop853::A14_10, dop853::A14_11, dop853::A14_12, dop853::A14_13, 0.0, 0.0, 0.0],
        [dop853::A15_1, 0.0, 0.0, 0.0, 0.0, dop853::A15_6, dop853::A15_7, dop853::A15_8, 0.0, 0.0, dop853::A15_11, dop853::A15_12, dop853::A15_13, dop853::A15_14, 0.0, 0.0],
        [dop853::A16_1, 0.0, 0.0, 0.0, 0.0, dop853::A16_6, dop853::A16_7, dop853::A16_8, dop853::A16_9, 0.0, 0.0, 0.0, dop853::A16_13, dop853::A16_14, dop853::A16_15, 0.0],
    ];
    #[rustfmt::skip]
    const B: [f64; 16] = [dop853::B1, 0.0, 0.0, 0.0, 0.0, dop853::B6, dop853::B7, dop853::B8, dop853::B9, dop853::B10, dop853::B11, dop853::B12, 0.0, 0.0, 0.0, 0.0];
    // the 3rd-order difference y8 − y3 = h (Σ b_j k_j − BHH1 k_1 − BHH2 k_9 − BHH3 k_12)
    #[rustfmt::skip]
    const ERROR: ErrorEstimate<16> = ErrorEstimate::Stretched {
        e5: [dop853::ER1, 0.0, 0.0, 0.0, 0.0, dop853::ER6, dop853::ER7, dop853::ER8, dop853::ER9, dop853::ER10, dop853::ER11, dop853::ER12, 0.0, 0.0, 0.0, 0.0],
        e3: [dop853::B1 - dop853::BHH1, 0.0, 0.0, 0.0, 0.0, dop853::B6, dop853::B7, dop853::B8, dop853::B9 - dop853::BHH2, dop853::B10, dop853::B11, dop853::B12 - dop853::BHH3, 0.0, 0.0, 0.0, 0.0],
    };
    #[rustfmt::skip]
    const DENSE_ROWS: [[f64; 16]; 4] = [
        [dop853::D4_1, 0.0, 0.0, 0.0, 0.0, dop853::D4_6, dop853::D4_7, dop853::D4_8, dop853::D4_9, dop853::D4_10, dop853::D4_11, dop853::D4_12, dop853::D4_13, dop853::D4_14, dop853::D4_15, dop853::D4_16],
        [dop853::D5_1, 0.0, 0.0, 0.0, 0.0, dop853::D5_6, dop853::D5_7, dop853::D5_8, dop853::D5_9, dop853::D5_10, dop853::D5_11, dop853::D5_12, dop853::D5_13, dop853::D5_14, dop853::D5_15, dop853::D5_16],
        [dop853::D6_1, 0.0, 0.0, 0.0, 0.0, dop853::D6_6, dop853::D6_7, dop853::D6_8, dop853::D6_9, dop853::D6_10, dop853::D6_11, dop853::D6_12, dop853::D6_13, dop853::D6_14, dop853::D6_15, dop853::D6_16],
        [dop853::D7_1, 0.0, 0.0, 0.0, 0.0, dop853::D7_6, dop853::D7_7, dop853::D7_8, dop853::D7_9, dop853::D7_10, dop853::D7_11, dop853::D7_12, dop853::D7_13, dop853::D7_14, dop853::D7_15, dop853::D7_16],
    ];
    // DOP853's defaults (WORK(2) to WORK(5)): no Lund stabilisation, expo = 1/8
    const CONTROL: Control = Control { expo: 1.0 / 8.0, beta: 0.0, safety: 0.9, fac_min: 0.333, fac_max: 6.0 };
}
