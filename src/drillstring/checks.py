"""Figure checks: the numbers behind every figure against committed baselines.

For each figure ``figures/<profile>/<name>.png`` the workflow also writes
``<name>.json`` with the data plotted.  This module compares every numeric value
of that data with ``tests/baselines/<profile>/<name>.json`` under a stated
tolerance *policy*, and checks that the image exists, opens and has the
baseline's pixel size.  It fails loudly, naming the figure, the quantity, the
values and the policy that rejected them::

    python -m drillstring.checks --profile quick            # check
    python -m drillstring.checks --profile quick --explain  # which policy each quantity gets
    python -m drillstring.checks --profile quick --update   # regenerate the baselines

Tolerance policy
----------------
Linear and deterministic numbers (modal frequencies, MAC, damping fits, FRF bands,
dispersion statistics of seeded random matrices, bit-torque and friction laws,
axial force, eccentricity, run settings, output instants) are compared tightly:
they depend on the platform only through round-off.  Time-domain results of the
stick-slip / impact runs do not: the regularised friction and the wall contact
make those runs chaotic, and a different CPU, BLAS build or thread count moves a
sample of a time history, and indicators such as the severity index S, by ~10 %
(README, "Known limitation").  Those quantities are compared through what the
figure claims (regime class, statistics over the plotted window) with the
tolerances below.  Every quantity is given exactly one rule of :data:`POLICY`
(an ordered list; the first rule whose figure pattern and quantity pattern both
match applies; the patterns are written not to overlap, the last rule is the
tight default).  ``--explain`` lists the rule of every quantity of a profile.

Kinds (tolerances as used in :data:`POLICY`):

``tight``
    ``|a - b| <= atol + rtol |b|`` per value, rtol 1e-6, atol 1e-9 (non-numbers:
    equal).  The default.
``exact``
    Labels and names: identical.
``negligible``
    Round-off residuals by construction (complete vs simplified model, identity
    errors): both values below a stated ``atol``; if the baseline itself is not
    negligible the comparison falls back to ``tight``.
``series_statistics``
    A raw time series (or whirl spectrum) of a nonlinear run is not compared
    sample by sample.  Over the whole plotted series (the window the figure
    shows): the mean within 5 % of ``max(|mean|, std)`` of the baseline, the
    standard deviation (RMS about the mean) within 25 % and the 5-95 % quantile
    range within 25 % of the baseline's; same length and same number of
    non-finite samples.  Round-off moves the phase of a chaotic run, which
    changes samples by O(100 %) but these statistics by a few per cent; a
    changed amplitude (a physics change) moves the spread.
``severity``
    Severity index S (Eq. 5.2): ``|dS| <= 0.15`` and the same side of the
    severity threshold 0.8.  S of a chaotic run moves by ~10 % with round-off
    (~0.1 at S ~ 1); 0.15 leaves a margin, and the class (the claim of the
    figure) must not change.
``whirl_frequency``
    A whirl / spectral-peak frequency: within one frequency bin of the
    spectrum it is read from (from the figure's ``frequency_resolution_hz`` or
    ``whirl_bin_hz``, else ``1.05 / (0.2 T)`` for a run of ``T`` s whose last 20 %
    is analysed).  A round-off change of the phase can move a peak by a bin; a
    change of direction (sign) or of the mode that whirls moves it by more.
``indicator``
    Other nonlinear scalar indicators (amplitudes, steady-window statistics,
    differences between two chaotic runs, periods): ``|a - b| <= atol + rtol |b|``
    with rtol 0.25 (2.5 x the ~10 % round-off movement) and a floor ``atol`` in
    the quantity's unit, stated per rule; ``None`` must stay ``None``.
``class``
    Regime classes and pass/fail flags of single runs or claims (severe,
    backward whirl, contact, diverged, identification claims): equal.
``class_grid``
    Class maps (Figs. 5.14-5.16: severe, backward whirl, contact, diverged; the
    text renderings of the maps): at most 10 % of the cells (rounded down) may
    change class; for ``severe`` a cell whose S (baseline or new) lies within
    0.15 of the threshold is exempt (it is the round-off band of S).
``map_statistics``
    Numeric maps and per-point Monte Carlo arrays (S, whirl frequency and
    r/r_c over the map grid; probabilities of Figs. 5.22-5.24; run RMS values of
    fig_mc_convergence): the grid mean within a stated absolute (or relative)
    tolerance, and per cell a stated tolerance that at most 10 % of the cells
    may exceed; for probabilities a cell must also keep its class
    (never / mixed / always) within the same 10 % allowance.
``fraction``
    Fractions and probabilities summarising a map (fraction severe, shares,
    mean probabilities): absolute tolerance, 0.1 (one cell in ten) unless stated;
    a single Monte Carlo probability (fig_mc_convergence) 0.3 (one of four runs
    changing class at the quick profile; about the Wilson half width at n = 4).
``count``
    Counts of cells or runs in a class: within 10 % (rounded down) of the number
    of cells or runs they count from.
``event``
    Instants of events (first contact, settling, onset of a difference; the
    onset W_ob of the severe zone): whether the event happens must agree; its
    value within a stated ``atol`` (or one step of the grid it is read from).
``derived``
    A deterministic function of another quantity ``follows`` (the damping of the
    mode nearest the whirl frequency; the Wilson half width of a probability):
    compared tightly while that quantity agrees tightly, otherwise left to that
    quantity's rule.
``display``
    A zoom window placed on the data: the same shape and the same width (tight);
    where it is placed carries no claim.
``not_compared``
    Carries no claim and is pure round-off (the instant of the largest
    round-off-level difference between the complete and simplified models).

Policy by figure (the patterns are in :data:`POLICY`; ``--explain`` prints the
decision for every quantity):

================================================  ==========================================================
figure                                            kinds
================================================  ==========================================================
fig_3_4_bit_torque, fig_3_5_friction              tight (closed-form laws on fixed grids)
fig_4_1_damping_fits, fig_5_10_damping_ratios     tight (least-squares fits; eigenvalues and damping laws)
fig_5_1_eccentricity, fig_a_2_axial_force         tight (geometry; statics)
fig_5_2_natural_frequencies, fig_5_4_mac          tight (eigenproblems of the FE model)
fig_5_17/5_18 dispersion                          tight (seeded random matrices, linear algebra);
                                                  negligible (identity_error, round-off by construction)
fig_5_19/5_20/5_21 FRF                            tight (linear solves over seeded samples)
fig_5_5/5_6/5_7 complete vs simplified,           series_statistics (radial_mm/*, bit_speed_rad_s/*);
fig_d_1/d_2/d_3 full vs reduced                   negligible (complete-vs-simplified differences);
                                                  indicator (reduced-vs-complete differences, r/r_c);
                                                  severity, whirl_frequency, class, event;
                                                  display (zoom_s); not_compared (argmax instant of a
                                                  round-off difference); tight (settings, t_s)
fig_5_8 bit speed, fig_5_9 whirl,                 series_statistics (bit_speed_rad_s/*, radial_mm/*,
fig_5_11/5_12/5_13 damping models                 spectrum_mm/*); severity; whirl_frequency; indicator
                                                  (amplitudes, steady statistics, periods, spectral
                                                  extents, differences to the Rayleigh run); class; event;
                                                  derived (nearest lateral mode); tight (settings, t_s,
                                                  spectrum_hz, rolling-whirl frequency, damping ranges,
                                                  values typed from the dissertation)
fig_5_14/5_15/5_16 maps                           map_statistics (severity_index, whirl_frequency_hz,
                                                  max_radial_over_clearance); class_grid (severe,
                                                  backward_whirl, contact, diverged, text_map); fraction;
                                                  count; event (severe onset W_ob); whirl_frequency,
                                                  indicator (summary S and whirl values); tight (grid,
                                                  settings, lateral modes, damping in band)
fig_5_22/5_23/5_24 probability maps               map_statistics (p_*, valid/diverged counts); derived
                                                  (Wilson half widths); count; fraction; indicator;
                                                  class_grid (text_map); tight (grid, settings)
fig_mc_convergence                                map_statistics (run_rms_mm, quadratic_mean_mm);
                                                  indicator (relative changes, CV); count; fraction;
                                                  tight (settings, points)
identification                                    class (verdict matrix, counts, tie, chosen candidate,
                                                  lever-arm checks); severity (ensemble S of the cases);
                                                  exact (names)
torque_budget                                     class (linear-check verdicts, sensitivity counts and
                                                  verdicts); severity (S of the cases); indicator (torques,
                                                  band RMS, linear ratios, needed scale)
================================================  ==========================================================

The baselines store the numbers only (and the tight default under
``"tolerance"``); the policy lives here, so changing a tolerance never needs new
baselines.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from .provenance import atomic_path



def checkout_root() -> Path | None:
    """The checkout the baselines live in: the one whose ``src/drillstring`` this code is, else the working
    directory when it is a checkout (it has ``tests/baselines``); None for an installed package run elsewhere."""
    here = Path(__file__).resolve().parent
    if here.parent.name == "src" and (here.parents[1] / "tests" / "baselines").is_dir():
        return here.parents[1]
    cwd = Path.cwd()
    return cwd if (cwd / "tests" / "baselines").is_dir() else None


ROOT = checkout_root() or Path.cwd()
DEFAULT = {"rtol": 1e-6, "atol": 1e-9}
# name prefix -> tight tolerance (first match wins); overrides DEFAULT for the rules of kind "tight"
TOLERANCES: dict[str, dict] = {}

SKIP_KEYS = {"metadata"}
# quantities that change from run to run without the results changing
VOLATILE = ("wall_time", "created", "code_version", "parameter_file", "elapsed")

SEVERITY_THRESHOLD = 0.8  # Sec. 5.3: S > 0.8 is severe stick-slip (the figures store it as severity_threshold)
S_ATOL = 0.15  # S of a chaotic run moves by ~10 % with round-off; 0.15 at S ~ 1 leaves a margin
INDICATOR_RTOL = 0.25  # 2.5 x the ~10 % round-off movement of the indicators of chaotic runs
MAX_FLIP_FRACTION = 0.1  # share of the cells of a map that may change class (rounded down)
SERIES = {"mean_rtol": 0.05, "spread_rtol": 0.25}
STEADY_FRACTION = 0.2  # the last 20 % of a run is analysed (analysis.steady_state_fraction)


@dataclass(frozen=True)
class Rule:
    """One line of the policy: figures (regex) x quantities (regex) -> a kind of comparison."""

    figures: str
    keys: str
    kind: str
    reason: str
    params: Mapping[str, Any] = field(default_factory=dict)

    def match(self, name: str, key: str) -> re.Match | None:
        if re.fullmatch(self.figures, name) is None:
            return None
        return re.fullmatch(self.keys, key)


# figure groups
_REDUCED = r"fig_5_(8|9|11|12|13)_.*"  # runs of the reduced model (20 s at the quick profile)
_FULL = r"fig_5_[5-7]_.*|fig_d_[1-3]_.*"  # runs of the full / complete models (0.5 s at the quick profile)
_TH = rf"{_REDUCED}|{_FULL}"
_MAPS = r"fig_5_1[4-6]_map_.*"
_PMAPS = r"fig_5_2[2-4]_probability_.*"
_MC = r"fig_mc_convergence"
_ID = r"identification"
_TB = r"torque_budget"
_NONLINEAR = "|".join([_TH, _MAPS, _PMAPS, _MC, _ID, _TB])
_P = r"(.*\.)?"  # any prefix of nested keys

_IND = {"rtol": INDICATOR_RTOL}
_MAP_FLIPS = {"max_fraction": MAX_FLIP_FRACTION}

POLICY: list[Rule] = [
    # ------------------------------------------------------------ linear and deterministic figures
    Rule(r"fig_3_4_bit_torque", r".*", "tight", "closed-form bit-torque law on a fixed speed grid"),
    Rule(r"fig_3_5_friction", r".*", "tight", "closed-form regularised friction law on a fixed slip grid"),
    Rule(r"fig_4_1_damping_fits", r".*", "tight", "least-squares fits of the damping laws: linear algebra"),
    Rule(r"fig_5_10_damping_ratios", r".*", "tight", "damping laws at the eigenfrequencies: linear"),
    Rule(r"fig_5_1_eccentricity", r".*", "tight", "eccentricity of the sections: geometry"),
    Rule(r"fig_a_2_axial_force", r".*", "tight", "axial force: statics"),
    Rule(r"fig_5_2_natural_frequencies", r".*", "tight", "natural frequencies: generalised eigenproblem"),
    Rule(r"fig_5_4_mac", r".*", "tight", "MAC between meshes: eigenvectors of the FE models"),
    Rule(r"fig_5_1[78]_.*", r"identity_error\..*", "negligible",
         "identity errors are round-off by construction", {"atol": 1e-10}),
    Rule(r"fig_5_1[78]_.*", r"(?!identity_error\.).*", "tight",
         "dispersion statistics: seeded random damping matrices and linear algebra"),
    Rule(r"fig_5_(19|20|21)_frf_.*", r".*", "tight", "FRF bands: linear solves over seeded random samples"),
    # ------------------------------------------------------------ every nonlinear figure: names
    Rule(_NONLINEAR, rf"{_P}(case|damping|model_default)|(candidates|claims)\[\d+\]", "exact",
         "labels and names of cases, damping laws and candidates"),
    # ------------------------------------------------------------ time histories (Figs. 5.5-5.9, 5.11-5.13, D.1-D.3)
    Rule(_TH, r"wob_kN|rpm|duration_s|clearance_m|outer_radius_m|steady_fraction|severity_threshold|common_span_s"
              r"|full_duration_s|reduced_duration_s|t_s|omega_rad_s/\w+|summary\.\w+\.(wob_kN|rpm)",
         "tight", "run settings and output instants: inputs, deterministic"),
    Rule(_TH, rf"{_P}dissertation_\w+", "tight", "values typed from the dissertation"),
    Rule(_TH, r"damping_ratio_range/\w+", "tight", "range of the modal damping ratios: linear"),
    Rule(_TH, r"damping_ratio_at_drive\.\w+\.[\w. ]+", "tight", "each law's damping ratio at the drive frequencies: linear"),
    Rule(_TH, rf"spectrum_hz/\w+|{_P}(rolling_whirl_hz(_stored)?|frequency_resolution_hz|synchronous_frequency_hz"
              r"|windows\[\d+\]\.start_s)",
         "tight", "frequency grids, the rolling-whirl and synchronous frequencies (geometry and speed), window starts"),
    Rule(_TH, r"(radial_mm|bit_speed_rad_s|spectrum_mm)/\w+", "series_statistics",
         "time series / whirl spectrum of a chaotic run: the phase moves with round-off, the statistics do not",
         SERIES),
    Rule(_TH, r"zoom_s", "display", "zoom panel placed on the largest difference of two runs"),
    Rule(_TH, rf"{_P}(severity_index|severity_index_last_half|severity_before_contact|severity_index_common_window)",
         "severity", "severity index of a stick-slip run", {"atol": S_ATOL}),
    Rule(_TH, rf"{_P}(severe|backward_whirl|contact|contact_any_node|diverged)", "class",
         "regime class of a run: the claim of the figure"),
    Rule(_TH, rf"{_P}(first_contact_(any|observation)_node_s|bit_speed_settled_s|radial_onset_s)"
              r"|comparisons\.reduced_vs_\w+\.max_bit_speed_difference_at_s",
         "event", "instant of an event in a chaotic run: whether it happens, and roughly when", {"atol": 2.0}),
    Rule(_FULL, r"indicators\.(complete|simplified)\.whirl_frequency_hz", "whirl_frequency",
         "whirl frequency of the short full-model run (one bin of its steady window)",
         {"duration_key": "duration_s|full_duration_s"}),
    Rule(_FULL, r"indicators\.reduced\.whirl_frequency_hz", "whirl_frequency",
         "whirl frequency of the reduced run (one bin of its steady window)", {"duration_key": "reduced_duration_s"}),
    Rule(_REDUCED, rf"{_P}(whirl_frequency_hz(_stored)?|spectrum_peak_hz|largest_forward_hz|windows\[\d+\]\.largest_hz)",
         "whirl_frequency", "whirl / spectral-peak frequency of a chaotic run (one bin)",
         {"bin_key": "frequency_resolution_hz", "duration_key": "duration_s"}),
    Rule(_REDUCED, rf"{_P}largest_backward_hz", "indicator",
         "frequency of the largest backward peak, a minor peak whose bin moves with the phase", {"atol": 1.0}),
    Rule(_REDUCED, rf"{_P}extent_(10pct|1pct|common_level)_hz", "indicator",
         "extent of a chaotic whirl spectrum above a level (Hz)", {**_IND, "atol": 0.26}),
    Rule(_REDUCED, rf"{_P}(steady_radial_(mean|max|std)_mm|spectrum_peak_mm|peak_amplitude_mm|mirror_amplitude_mm"
                   r"|synchronous_amplitude_mm|largest_(forward|backward)_mm|windows\[\d+\]\.(largest|synchronous)_mm)",
         "indicator", "radial amplitude / spectral amplitude of a chaotic run (mm)", {**_IND, "atol": 0.5}),
    Rule(_TH, rf"{_P}(max_radial_over_clearance(_any_node)?|steady_radial_(mean|max)_over_clearance"
              r"|steady_fraction_in_contact)",
         "indicator", "radial displacement relative to the clearance / contact share of a chaotic run",
         {**_IND, "atol": 0.02}),
    Rule(_REDUCED, rf"{_P}steady_bit_speed_(mean|min|max)_rad_s", "indicator",
         "bit-speed statistic of the steady window of a stick-slip run (rad/s)", {**_IND, "atol": 0.25}),
    Rule(_REDUCED, rf"{_P}torsional_period_s", "indicator", "stick-slip period of a chaotic run (s)", _IND),
    Rule(_REDUCED, rf"{_P}nearest_(lateral_mode|lateral_hz|damping_ratio|decay_time_s)", "derived",
         "linear property of the lateral mode nearest the whirl frequency", {"follows": "whirl_frequency_hz"}),
    Rule(_REDUCED, r"summary\.\w+\.max_radial_difference_to_rayleigh_mm", "indicator",
         "largest difference of two chaotic runs (damping laws, mm): small against the 87 mm clearance",
         {"rtol": 0.5, "atol": 2.0}),
    Rule(_REDUCED, r"summary\.\w+\.max_bit_speed_difference_to_rayleigh_rad_s", "indicator",
         "largest bit-speed difference of two chaotic runs (damping laws, rad/s)", {"rtol": 0.5, "atol": 0.2}),
    Rule(_FULL, r"(comparisons\.complete_vs_simplified\.)?(max_radial_difference_(mm|over_clearance)"
                r"|rms_radial_difference_mm|max_bit_speed_difference_(rad_s|over_omega))",
         "negligible", "complete and simplified models agree to round-off (the claim of Figs. 5.5-5.7)",
         {"atol": 1e-6}),
    Rule(_FULL, r"comparisons\.complete_vs_simplified\.max_bit_speed_difference_at_s", "not_compared",
         "instant of the largest round-off-level difference: no claim"),
    Rule(_FULL, r"comparisons\.reduced_vs_\w+\.(max|rms)_radial_difference_mm", "indicator",
         "how far the reduced model is from the full ones (mm)", {**_IND, "atol": 0.1}),
    Rule(_FULL, r"comparisons\.reduced_vs_\w+\.(max_radial_difference_over_clearance|max_bit_speed_difference_over_omega)",
         "indicator", "how far the reduced model is from the full ones (relative)", {**_IND, "atol": 0.002}),
    Rule(_FULL, r"comparisons\.reduced_vs_\w+\.max_bit_speed_difference_rad_s", "indicator",
         "how far the reduced model is from the full ones (rad/s)", {**_IND, "atol": 0.02}),
    # ------------------------------------------------------------ maps (Figs. 5.14-5.16)
    Rule(_MAPS, r"wob_kN|rpm|duration_s|whirl_bin_hz|severity_threshold|rolling_ratio\.\w+|lateral_band_hz"
                r"|lateral_mode_shift_median|lateral_modes_in_band\.\w+|damping_in_band\..*|(reference\.)?summary\.points"
                r"|reference\.changes\.points_compared",
         "tight", "grid, settings and linear (modal) quantities of the map"),
    Rule(_MAPS, r"severity_index", "map_statistics", "severity index over the map grid",
         {"mean_atol": 0.05, "cell_atol": S_ATOL, **_MAP_FLIPS}),
    Rule(_MAPS, r"whirl_frequency_hz", "map_statistics", "whirl frequency over the map grid (one bin per cell)",
         {"cell_bin_key": "whirl_bin_hz", **_MAP_FLIPS}),
    Rule(_MAPS, r"max_radial_over_clearance", "map_statistics", "largest r/r_c over the map grid",
         {"mean_atol": 0.05, "cell_rtol": INDICATOR_RTOL, "cell_atol": 0.02, **_MAP_FLIPS}),
    Rule(_MAPS, r"severe", "class_grid", "severe cells of the map; cells within the S tolerance of 0.8 may flip",
         {**_MAP_FLIPS, "severity_key": "severity_index", "band": S_ATOL}),
    Rule(_MAPS, r"backward_whirl|contact|diverged", "class_grid", "regime class of each map cell", _MAP_FLIPS),
    Rule(_MAPS + "|" + _PMAPS, r"text_map\[\d+\]", "class_grid", "text rendering of the class map", _MAP_FLIPS),
    Rule(_MAPS, r"(reference\.)?summary\.\w*(fraction|share)\w*", "fraction",
         "fractions / shares of map cells in a class", {"atol": 0.1}),
    Rule(_MAPS, r"band_shares\.\w+\.\w+", "fraction",
         "share of a law's map cells in a class, per speed band (the laws compared)", {"atol": 0.1}),
    Rule(_MAPS, r"(reference\.)?summary\.mean_severity_\w+", "indicator", "mean S over a set of map cells",
         {"atol": 0.1}),
    Rule(_MAPS, r"(reference\.)?summary\.(mean_abs_backward_whirl_hz|max_abs_whirl_hz)", "whirl_frequency",
         "whirl frequency summarised over the map (one bin)", {"bin_key": "whirl_bin_hz"}),
    Rule(_MAPS, r"(reference\.)?summary\.(rolling_section_counts\.\w+|max_distinct_backward_frequencies_per_speed)",
         "count", "number of map cells in a class", {"total": "points", **_MAP_FLIPS}),
    Rule(_MAPS, r"severe_onset_wob_kN\.\w+", "event", "W_ob at which the severe zone starts, per speed",
         {"step_of": "wob_kN"}),
    Rule(_MAPS, r"reference\.changes\.(severe|backward_whirl|contact|became_\w+|no_longer_\w+)", "count",
         "cells whose class differs from the Rayleigh map", {"total": "points_compared", **_MAP_FLIPS}),
    Rule(_MAPS, r"reference\.changes\.(max|median)_abs_severity_difference", "indicator",
         "difference of S to the Rayleigh map (two chaotic maps)", {"atol": S_ATOL}),
    # ------------------------------------------------------------ probability maps (Figs. 5.22-5.24)
    Rule(_PMAPS, r"wob_kN|rpm|samples|dispersion|duration_s|summary\.(points|samples|duration_s|dispersion)",
         "tight", "grid and settings of the Monte Carlo map"),
    Rule(_PMAPS, r"p_(severe|backward|contact)", "map_statistics",
         "probability per map point (Monte Carlo over random damping)",
         {"mean_atol": 0.1, "cell_atol": 0.3, "classes": "probability", **_MAP_FLIPS}),
    Rule(_PMAPS, r"valid_count|diverged_count", "map_statistics", "runs per point that did (not) diverge",
         {"cell_atol": 1.0, **_MAP_FLIPS}),
    Rule(_PMAPS, r"wilson_half_width_(severe|backward)", "derived", "Wilson half width: a function of p and n",
         {"follows": r"p_\1"}),
    Rule(_PMAPS, r"summary\.(severe|backward)\.(never|always|mixed|unknown)", "count",
         "number of map points in a probability class", {"total": "points", **_MAP_FLIPS}),
    Rule(_PMAPS, r"summary\.(mean_p_\w+|p_\w+_given_\w+|share_of_always_severe_points_in_corner|largest_wilson_half_width)",
         "fraction", "probabilities / shares summarised over the map", {"atol": 0.1}),
    Rule(_PMAPS, r"band_means\.\w+\.\w+", "fraction",
         "mean probability of a law per speed band (the laws compared)", {"atol": 0.1}),
    Rule(_PMAPS, r"summary\.(median|largest)_spread_of_S_over_runs", "indicator",
         "spread of S over the runs of a point (chaotic runs)", {"atol": S_ATOL}),
    Rule(_PMAPS, r"summary\.median_cv_of_radial_rms", "indicator",
         "coefficient of variation of the radial RMS over the runs of a point", {"atol": 0.1}),
    # ------------------------------------------------------------ Monte Carlo convergence
    Rule(_MC, r"samples|reference_relative_change|points|requested_points", "tight", "settings and points"),
    Rule(_MC, r"[^/]+/\w+/(run_rms_mm|quadratic_mean_mm)", "map_statistics",
         "radial RMS per run / its running quadratic mean (chaotic runs)",
         {"mean_rtol": 0.1, "cell_rtol": INDICATOR_RTOL, "cell_atol": 0.5, **_MAP_FLIPS}),
    Rule(_MC, r"[^/]+/\w+/(relative_change|summary\.final_relative_change)", "indicator",
         "relative change of the running mean: compared against the 1 % criterion", {"atol": 0.005}),
    Rule(_MC, r"[^/]+/\w+/summary\.cv_of_run_rms", "indicator", "CV of the run RMS over the samples",
         {"atol": 0.1}),
    Rule(_MC, r"[^/]+/\w+/summary\.(valid_runs|n_settled_below_reference)", "count",
         "runs in a class", {"total": "samples", **_MAP_FLIPS}),
    Rule(_MC, r"[^/]+/\w+/summary\.p_(severe|backward)", "fraction",
         "probability at one point (one run of four changing class is 0.25)", {"atol": 0.3}),
    # ------------------------------------------------------------ identification of the stabilizers
    Rule(_ID, r"agrees|in_kind|verdict_matrix|best|tied\[\d+\]|lever_arm_agrees\.\w+|lever_arm_regime_changes", "class",
         "verdicts of the claims used for the identification, per candidate: each verdict is a class"),
    Rule(_ID, r"severity_\w+", "severity", "severity index of the documented cases", {"atol": S_ATOL}),
    # ------------------------------------------------------------ torque budget and sensitivity of the contact cases
    Rule(_TB, r"verdicts\.\w+|sensitivity_(agrees|in_kind|reproduces)\.\w+", "class",
         "verdicts of the linear check and of the sensitivity study, per case and candidate: each is a class"),
    Rule(_TB, r"\w+_S", "severity", "severity index of a contact case over the budget's window", {"atol": S_ATOL}),
    Rule(_TB, r"\w+_(band_rms_Nm|mean_Nm|bit_speed_band_rms|linear_band_ratio|needed_scale)", "indicator",
         "torques and bit-speed fluctuations of a run with wall contact: chaotic indicators", {**_IND, "atol": 1e-6}),
]
DEFAULT_RULE = Rule(r".*", r".*", "tight", "not listed: linear and deterministic by default")


# ----------------------------------------------------------------------------- data access
def _is_number(x) -> bool:
    return x is None or (isinstance(x, (int, float)) and not isinstance(x, str))


def _leaves(node, prefix=""):
    """Yield (dotted key, value) for every leaf of a JSON document.

    Lists of numbers become 1-D arrays, lists of equal-length lists of numbers 2-D
    arrays (maps), ``None`` in them NaN; other lists are walked with ``[i]`` keys.
    """
    if isinstance(node, dict):
        for k, v in node.items():
            if (prefix == "" and k in SKIP_KEYS) or any(tag in str(k) for tag in VOLATILE):
                continue
            yield from _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(node, list) and node and all(_is_number(x) for x in node):
        yield prefix, np.array([np.nan if x is None else x for x in node], dtype=float)
    elif (isinstance(node, list) and node and all(isinstance(r, list) and r and all(_is_number(x) for x in r)
                                                  for r in node) and len({len(r) for r in node}) == 1):
        yield prefix, np.array([[np.nan if x is None else x for x in r] for r in node], dtype=float)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, f"{prefix}[{i}]")
    else:
        yield prefix, node


#: numbers files of a figures folder that are not a figure's (the tables notebook's CSV index)
NOT_FIGURE_DATA = ("tables.json",)


def _figure_data(figures_dir: Path) -> list[Path]:
    """The numbers files of the figures: every ``*.json`` of the folder (``fig_*``, the identification study's,
    the torque budget's) but :data:`NOT_FIGURE_DATA`."""
    return sorted(p for p in figures_dir.glob("*.json") if p.name not in NOT_FIGURE_DATA)


def tolerance(name: str) -> dict:
    """The tight tolerance of a figure (``TOLERANCES`` override, else ``DEFAULT``)."""
    for prefix, tol in TOLERANCES.items():
        if name.startswith(prefix):
            return tol
    return DEFAULT


def policy_for(name: str, key: str, policy: list[Rule] | None = None) -> Rule:
    """The rule that decides how quantity ``key`` of figure ``name`` is compared."""
    return _rule(name, key, POLICY if policy is None else policy)[0]


def _rule(name: str, key: str, policy: list[Rule]) -> tuple[Rule, re.Match]:
    for rule in policy:
        m = rule.match(name, key)
        if m is not None:
            return rule, m
    return DEFAULT_RULE, re.fullmatch(".*", key)


def _sibling(leaves: Mapping[str, Any], key: str, names: str):
    """The value of a quantity named ``names`` (``a|b``) next to ``key`` or in a parent of it."""
    parts = key.split(".")
    for i in range(len(parts) - 1, -1, -1):
        for sib in names.split("|"):
            cand = ".".join(parts[:i] + [sib])
            if cand in leaves:
                return leaves[cand]
    return None


def _numeric(x) -> np.ndarray | None:
    """A float array of a leaf (None -> NaN), or None for strings and other non-numbers."""
    if isinstance(x, np.ndarray):
        return x.astype(float)
    if _is_number(x):
        return np.atleast_1d(np.asarray(np.nan if x is None else x, dtype=float))
    return None


def _fmt(x) -> str:
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float):
        return f"{float(x):.6g}"
    return repr(x)


def _at(arr: np.ndarray, flat: int):
    idx = np.unravel_index(flat, arr.shape)
    return idx[0] if arr.ndim == 1 else tuple(int(i) for i in idx)


# ----------------------------------------------------------------------------- comparisons
@dataclass
class _Ctx:
    name: str
    key: str
    rule: Rule
    match: re.Match
    new: Mapping[str, Any]
    base: Mapping[str, Any]

    def say(self, text: str, tol: str) -> str:
        return f"{self.name}: {self.key!r} {text} ({tol}; policy {self.rule.kind})"


def _cmp_tight(c: _Ctx, a, b, p) -> list[str]:
    rtol, atol = p.get("rtol", DEFAULT["rtol"]), p.get("atol", DEFAULT["atol"])
    if isinstance(b, np.ndarray) or (isinstance(b, (int, float)) and not isinstance(b, bool)):
        a_arr, b_arr = _numeric(a), _numeric(b)
        if a_arr is None:
            return [c.say(f"= {a!r}, baseline {_fmt(b)}", "a number expected")]
        if a_arr.shape != b_arr.shape:
            return [f"{c.name}: {c.key!r} has shape {a_arr.shape}, baseline {b_arr.shape}"]
        ok = np.isclose(a_arr, b_arr, rtol=rtol, atol=atol, equal_nan=True)
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            return [f"{c.name}: {c.key!r} moved at index {_at(a_arr, i)}: {float(a_arr.flat[i])!r} vs baseline "
                    f"{float(b_arr.flat[i])!r} ({int((~ok).sum())} of {ok.size} values outside rtol={rtol}, atol={atol}; "
                    f"policy {c.rule.kind})"]
        return []
    if a != b:
        return [c.say(f"= {a!r}, baseline {b!r}", "must be equal")]
    return []


def _equal(c: _Ctx, a, b, what: str) -> list[str]:
    a_arr, b_arr = _numeric(a), _numeric(b)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if a_arr is None or b_arr is None or a_arr.shape != b_arr.shape:
            return [f"{c.name}: {c.key!r} has shape {np.shape(a)}, baseline {np.shape(b)}"]
        bad = ~((a_arr == b_arr) | (np.isnan(a_arr) & np.isnan(b_arr)))
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            return [c.say(f"{what} at index {_at(a_arr, i)}: {_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])} "
                          f"({int(bad.sum())} of {bad.size} differ)", "must be equal")]
        return []
    if type(a) is not type(b) and not (_is_number(a) and _is_number(b) and a is not None and b is not None):
        return [c.say(f"{what}: {a!r}, baseline {b!r}", "must be equal")]
    if a != b:
        return [c.say(f"{what}: {a!r}, baseline {b!r}", "must be equal")]
    return []


def _cmp_exact(c, a, b, p):
    return _equal(c, a, b, "changed")


def _cmp_class(c, a, b, p):
    return _equal(c, a, b, "changed class")


def _pair(c: _Ctx, a, b) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Both values as float arrays of one shape, or the problem why not (None-ness, type, shape)."""
    a_arr, b_arr = _numeric(a), _numeric(b)
    if a_arr is None or b_arr is None:
        return None, None, _equal(c, a, b, "changed")
    if (a is None) != (b is None):
        return None, None, [c.say(f"= {_fmt(a)}, baseline {_fmt(b)}", "None (no such event / no such cells) "
                                                                      "must stay None")]
    if a_arr.shape != b_arr.shape:
        return None, None, [f"{c.name}: {c.key!r} has shape {a_arr.shape}, baseline {b_arr.shape}"]
    return a_arr, b_arr, []


def _within(c: _Ctx, a, b, tol: np.ndarray | float, tol_text: str) -> list[str]:
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    nan_a, nan_b = np.isnan(a_arr), np.isnan(b_arr)
    tol = np.broadcast_to(np.asarray(tol, dtype=float), b_arr.shape)
    bad = (nan_a != nan_b) | (~nan_a & ~nan_b & ~(np.abs(a_arr - b_arr) <= tol))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        where = "" if a_arr.size == 1 else f" at index {_at(a_arr, i)}"
        more = "" if a_arr.size == 1 else f", {int(bad.sum())} of {bad.size} values outside"
        return [c.say(f"= {_fmt(a_arr.flat[i])}{where}, baseline {_fmt(b_arr.flat[i])}{more}",
                      f"allowed ±{float(tol.flat[i]):.3g}: {tol_text}")]
    return []


def _cmp_indicator(c, a, b, p):
    rtol, atol = p.get("rtol", 0.0), p.get("atol", 0.0)
    b_arr = _numeric(b)
    tol = atol + rtol * np.abs(np.nan_to_num(b_arr)) if b_arr is not None else atol
    return _within(c, a, b, tol, f"atol {atol:g} + rtol {rtol:g} x |baseline|")


def _cmp_fraction(c, a, b, p):
    return _within(c, a, b, p["atol"], f"absolute {p['atol']:g}")


def _threshold(c: _Ctx, p) -> float:
    t = _sibling(c.base, c.key, "severity_threshold")
    return float(t) if isinstance(t, (int, float)) and not isinstance(t, bool) else p.get("threshold", SEVERITY_THRESHOLD)


def _cmp_severity(c, a, b, p):
    problems = _within(c, a, b, p["atol"], f"|dS| <= {p['atol']:g}")
    if problems:
        return problems
    a_arr, b_arr = _numeric(a), _numeric(b)
    thr = _threshold(c, p)
    ok = np.isnan(a_arr) | np.isnan(b_arr) | ((a_arr > thr) == (b_arr > thr))
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        return [c.say(f"= {_fmt(a_arr.flat[i])}, baseline {_fmt(b_arr.flat[i])}: crosses the severity threshold "
                      f"{thr:g}", "the class S > threshold must not change")]
    return []


def _bin(c: _Ctx, p) -> float:
    if "bin_key" in p:
        v = _sibling(c.base, c.key, p["bin_key"])
        if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:
            return 1.01 * float(v)
    if "duration_key" in p:
        v = _sibling(c.base, c.key, p["duration_key"])
        if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:
            return 1.05 / (STEADY_FRACTION * float(v))
    return float(p.get("bin", 0.26))


def _cmp_whirl(c, a, b, p):
    width = _bin(c, p)
    return _within(c, a, b, width, "one frequency bin of the spectrum")


def _cmp_negligible(c, a, b, p):
    atol = p["atol"]
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    if not (np.abs(b_arr) <= atol).all():  # the baseline is not negligible: compare it as a number
        return _cmp_tight(c, a, b, tolerance(c.name))
    if not (np.abs(a_arr) <= atol).all():
        i = int(np.flatnonzero(~(np.abs(a_arr) <= atol))[0])
        return [c.say(f"= {_fmt(a_arr.flat[i])}, baseline {_fmt(b_arr.flat[i])}",
                      f"must stay below {atol:g} (round-off level)")]
    return []


def _cmp_event(c, a, b, p):
    if "step_of" in p:
        grid = _sibling(c.base, c.key, p["step_of"])
        grid = _numeric(grid)
        atol = 1.01 * float(np.max(np.abs(np.diff(grid)))) if grid is not None and grid.size > 1 else 0.0
        text = f"one step of {p['step_of']}"
    else:
        atol, text = p["atol"], f"absolute {p['atol']:g}"
    if (a is None) != (b is None):
        return [c.say(f"= {_fmt(a)}, baseline {_fmt(b)}", "whether the event happens must agree")]
    if a is None:
        return []
    return _within(c, a, b, atol, text)


def _stats(x: np.ndarray) -> dict[str, float]:
    q05, q95 = np.quantile(x, [0.05, 0.95])
    return {"mean": float(np.mean(x)), "std": float(np.std(x)), "range": float(q95 - q05)}


def _cmp_series(c, a, b, p):
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    fa, fb = np.isfinite(a_arr), np.isfinite(b_arr)
    if fa.sum() != fb.sum():
        return [c.say(f"has {int((~fa).sum())} non-finite samples, baseline {int((~fb).sum())}",
                      "a diverged run is a change of class")]
    if not fb.any():
        return []
    sa, sb = _stats(a_arr[fa]), _stats(b_arr[fb])
    floor = p.get("atol", 1e-9)
    mr, sr = p["mean_rtol"], p["spread_rtol"]
    checks = [("mean", mr * max(abs(sb["mean"]), sb["std"]) + floor, f"{mr:.0%} of max(|mean|, std) of the baseline"),
              ("std", sr * sb["std"] + floor, f"{sr:.0%} of the baseline's"),
              ("range", sr * sb["range"] + floor, f"{sr:.0%} of the baseline's")]
    label = {"mean": "mean", "std": "standard deviation", "range": "5-95 % quantile range"}
    out = []
    for stat, tol, text in checks:
        if not abs(sa[stat] - sb[stat]) <= tol:
            out.append(c.say(f"{label[stat]} {_fmt(sa[stat])} vs baseline {_fmt(sb[stat])} over the {fb.sum()} samples",
                             f"allowed ±{tol:.3g}: {text}"))
    return out


def _allowed(n: int, p) -> int:
    return int(math.floor(p.get("max_fraction", MAX_FLIP_FRACTION) * n + 1e-9))


def _cmp_class_grid(c, a, b, p):
    if isinstance(a, str) and isinstance(b, str):
        if len(a) != len(b):
            return [c.say(f"= {a!r}, baseline {b!r}", "the rendering must keep its size")]
        diff = np.array([x != y for x, y in zip(a, b)], dtype=bool)
        exempt = np.zeros_like(diff)
        a_arr, b_arr = np.array(list(a)), np.array(list(b))
    else:
        a_arr, b_arr, problems = _pair(c, a, b)
        if problems:
            return problems
        diff = ~((a_arr == b_arr) | (np.isnan(a_arr) & np.isnan(b_arr)))
        exempt = np.zeros_like(diff)
        if "severity_key" in p:
            thr = _threshold(c, p)
            for leaves in (c.base, c.new):
                s = _numeric(_sibling(leaves, c.key, p["severity_key"]))
                if s is not None and s.shape == diff.shape:
                    exempt |= np.abs(s - thr) <= p["band"]
    counted = diff & ~exempt
    allowed = _allowed(diff.size, p)
    if counted.sum() > allowed:
        i = int(np.flatnonzero(counted)[0])
        ex = f", {int((diff & exempt).sum())} more next to the threshold exempt" if (diff & exempt).any() else ""
        band = f", cells within {p['band']:g} of the severity threshold exempt" if "band" in p else ""
        return [c.say(f"{int(counted.sum())} of {diff.size} cells changed class (first at {_at(diff, i)}: "
                      f"{_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])}{ex})",
                      f"at most {allowed} may ({p.get('max_fraction', MAX_FLIP_FRACTION):.0%} of the cells{band})")]
    return []


def _prob_class(x: np.ndarray) -> np.ndarray:
    return np.where(np.isnan(x), -1, np.where(x <= 0.0, 0, np.where(x >= 1.0, 2, 1)))


def _cmp_map(c, a, b, p):
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    out = []
    fin = np.isfinite(a_arr) & np.isfinite(b_arr)
    if ("mean_atol" in p or "mean_rtol" in p) and fin.any():
        ma, mb = float(np.mean(a_arr[fin])), float(np.mean(b_arr[fin]))
        tol = p.get("mean_atol", 0.0) + p.get("mean_rtol", 0.0) * abs(mb)
        if not abs(ma - mb) <= tol:
            out.append(c.say(f"mean over the {int(fin.sum())} cells {_fmt(ma)} vs baseline {_fmt(mb)}",
                             f"allowed ±{tol:.3g}"))
    if "cell_bin_key" in p:
        cell_tol = _bin(c, {"bin_key": p["cell_bin_key"]}) + np.zeros_like(b_arr)
        text = "one frequency bin"
    else:
        cell_tol = p.get("cell_atol", 0.0) + p.get("cell_rtol", 0.0) * np.abs(np.nan_to_num(b_arr))
        text = f"atol {p.get('cell_atol', 0.0):g} + rtol {p.get('cell_rtol', 0.0):g} x |baseline|"
    bad = (np.isnan(a_arr) != np.isnan(b_arr)) | (fin & ~(np.abs(a_arr - b_arr) <= cell_tol))
    if p.get("classes") == "probability":
        bad |= _prob_class(a_arr) != _prob_class(b_arr)
        text += "; class never / mixed / always kept"
    allowed = _allowed(bad.size, p)
    if bad.sum() > allowed:
        i = int(np.flatnonzero(bad)[0])
        out.append(c.say(f"{int(bad.sum())} of {bad.size} cells outside (first at {_at(a_arr, i)}: "
                         f"{_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])})",
                         f"per cell {text}; at most {allowed} cells may be outside"))
    return out


def _cmp_count(c, a, b, p):
    total = p["total"]
    if isinstance(total, str):
        t = _sibling(c.base, c.key, total)
        total = int(t) if isinstance(t, (int, float)) and not isinstance(t, bool) else 0
    allowed = _allowed(total, p)
    return _within(c, a, b, allowed, f"{p.get('max_fraction', MAX_FLIP_FRACTION):.0%} of {total} (rounded down)")


def _cmp_derived(c, a, b, p):
    follows = c.match.expand(p["follows"])
    fa, fb = _sibling(c.new, c.key, follows), _sibling(c.base, c.key, follows)
    if fa is None and fb is None:
        return _cmp_tight(c, a, b, tolerance(c.name))
    if _cmp_tight(c, fa, fb, tolerance(c.name)):
        return []  # the quantity it follows moved: its own rule decides
    return _cmp_tight(c, a, b, tolerance(c.name))


def _cmp_display(c, a, b, p):
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    wa, wb = float(a_arr[-1] - a_arr[0]), float(b_arr[-1] - b_arr[0])
    tol = tolerance(c.name)
    if not math.isclose(wa, wb, rel_tol=tol["rtol"], abs_tol=tol["atol"]):
        return [c.say(f"width {_fmt(wa)} vs baseline {_fmt(wb)}", f"rtol={tol['rtol']}, atol={tol['atol']}")]
    return []


def _cmp_none(c, a, b, p):
    return []


KINDS: dict[str, Callable[[_Ctx, Any, Any, Mapping], list[str]]] = {
    "tight": lambda c, a, b, p: _cmp_tight(c, a, b, {**tolerance(c.name), **p}),
    "exact": _cmp_exact,
    "negligible": _cmp_negligible,
    "series_statistics": _cmp_series,
    "severity": _cmp_severity,
    "whirl_frequency": _cmp_whirl,
    "indicator": _cmp_indicator,
    "class": _cmp_class,
    "class_grid": _cmp_class_grid,
    "map_statistics": _cmp_map,
    "fraction": _cmp_fraction,
    "count": _cmp_count,
    "event": _cmp_event,
    "derived": _cmp_derived,
    "display": _cmp_display,
    "not_compared": _cmp_none,
}


def compare(name: str, data: dict, baseline: dict, *, policy: list[Rule] | None = None) -> list[str]:
    """Problems of figure ``name``'s data against its baseline document, each naming figure and quantity."""
    policy = POLICY if policy is None else policy
    problems = []
    base = dict(_leaves(baseline.get("data", {})))
    new = dict(_leaves(data))
    for key in sorted(set(base) | set(new)):
        if key not in new:
            problems.append(f"{name}: quantity {key!r} is in the baseline but missing from the figure data")
            continue
        if key not in base:
            problems.append(f"{name}: quantity {key!r} is new (not in the baseline); regenerate the baselines")
            continue
        rule, m = _rule(name, key, policy)
        ctx = _Ctx(name, key, rule, m, new, base)
        problems += KINDS[rule.kind](ctx, new[key], base[key], rule.params)
    return problems


def check(profile: str, figures_dir: Path | None = None, baselines_dir: Path | None = None, *,
          policy: list[Rule] | None = None) -> list[str]:
    figures_dir = Path(figures_dir or ROOT / "figures" / profile)
    baselines_dir = Path(baselines_dir or ROOT / "tests" / "baselines" / profile)
    problems = []
    baselines = sorted(baselines_dir.glob("*.json"))
    if not baselines:
        return [f"no baselines in {baselines_dir}; create them with python -m drillstring.checks --profile {profile} --update"]
    names = {p.stem for p in baselines}
    for produced in _figure_data(figures_dir):
        if produced.stem not in names:
            problems.append(f"{produced.stem}: figure has no baseline in {baselines_dir}")
    for bpath in baselines:
        name = bpath.stem
        baseline, why = _json_document(bpath, ("figure", "data"))
        if why:
            problems.append(f"{name}: baseline {_shown(bpath)} {why}; regenerate it with --update")
            continue
        png, data_path = figures_dir / f"{name}.png", figures_dir / f"{name}.json"
        if not png.exists() or not data_path.exists():
            problems.append(f"{name}: figure or its data is missing in {figures_dir}")
            continue
        try:
            size = image_size(png)
        except Exception as exc:  # a broken PNG
            problems.append(f"{name}: image {png} does not open ({exc})")
            continue
        if size != baseline.get("image_size"):
            problems.append(f"{name}: image size {size} px, baseline {baseline.get('image_size')}")
        data, why = _json_document(data_path, ())
        if why:
            problems.append(f"{name}: figure data {_shown(data_path)} {why}; rerun its figure")
            continue
        problems += compare(name, data, baseline, policy=policy)
    return problems


def _json_document(path: Path, keys: tuple[str, ...]) -> tuple[dict | None, str | None]:
    """A JSON object read from ``path`` with the given top-level keys, or ``(None, why not)``."""
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        return None, "is not text (a JSON file is expected)"
    except json.JSONDecodeError as exc:
        return None, f"is not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
    except OSError as exc:
        return None, f"cannot be read ({exc.strerror})"
    if not isinstance(doc, dict):
        return None, f"holds a JSON {type(doc).__name__}, not an object"
    missing = [k for k in keys if k not in doc]
    if missing:
        return None, f"lacks the key(s) {missing}"
    if "data" in keys and not isinstance(doc["data"], dict):
        return None, "has a 'data' that is not an object"
    return doc, None


def image_size(path: Path) -> list[int]:
    import matplotlib.image

    img = matplotlib.image.imread(path)
    return [int(img.shape[1]), int(img.shape[0])]


def explain(profile: str, baselines_dir: Path | None = None, *, policy: list[Rule] | None = None) -> list[str]:
    """One line per quantity of the baselines: figure, quantity, kind and the reason of its rule."""
    policy = POLICY if policy is None else policy
    baselines_dir = Path(baselines_dir or ROOT / "tests" / "baselines" / profile)
    lines = []
    for bpath in sorted(baselines_dir.glob("*.json")):
        for key, _ in _leaves(json.loads(bpath.read_text()).get("data", {})):
            rule = policy_for(bpath.stem, key, policy)
            params = ", ".join(f"{k}={v}" for k, v in rule.params.items())
            lines.append(f"{bpath.stem}\t{key}\t{rule.kind}{' (' + params + ')' if params else ''}\t{rule.reason}")
    return lines


class NothingToUpdate(RuntimeError):
    """``--update`` found no figure data to make baselines from."""


def update_baselines(profile: str, figures_dir: Path | None = None,
                     baselines_dir: Path | None = None) -> list[tuple[Path, str]]:
    """Rewrite the baselines from the current figures; (path, 'new' | 'changed' | 'unchanged') per baseline."""
    figures_dir = Path(figures_dir or ROOT / "figures" / profile)
    out_dir = Path(baselines_dir or ROOT / "tests" / "baselines" / profile)
    produced = _figure_data(figures_dir) if figures_dir.is_dir() else []
    if not produced:
        raise NothingToUpdate(f"nothing to update: no figure data (fig_*.json, identification.json, ...) in {figures_dir}; "
                              f"run the workflow for profile {profile!r} first")
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for data_path in produced:
        png = data_path.with_suffix(".png")
        data = json.loads(data_path.read_text())
        data.pop("metadata", None)
        doc = {"figure": data_path.stem, "image_size": image_size(png), "tolerance": tolerance(data_path.stem),
               "data": data}
        out = out_dir / data_path.name
        text = json.dumps(doc, indent=1) + "\n"
        status = "new" if not out.exists() else ("unchanged" if out.read_text() == text else "changed")
        if status != "unchanged":
            with atomic_path(out) as tmp:  # an interrupted update leaves every baseline whole
                tmp.write_text(text)
        written.append((out, status))
    return written


def update(profile: str, figures_dir: Path | None = None, baselines_dir: Path | None = None) -> list[Path]:
    return [p for p, _ in update_baselines(profile, figures_dir, baselines_dir)]


def _shown(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return os.fspath(path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Compare the numbers behind each figure with the committed baselines.")
    ap.add_argument("--profile", default="quick")
    ap.add_argument("--update", action="store_true", help="rewrite the baselines from the current figures")
    ap.add_argument("--explain", action="store_true", help="print the policy of every quantity of the baselines")
    ap.add_argument("--figures-dir", type=Path, default=None, help="default: figures/<profile>")
    ap.add_argument("--baselines-dir", type=Path, default=None, help="default: tests/baselines/<profile>")
    args = ap.parse_args(argv)
    if checkout_root() is None and args.baselines_dir is None:
        print(f"drillstring.checks: the baselines live in a checkout of the repository (tests/baselines/"
              f"{args.profile}/), and this drillstring is installed from a package ({Path(__file__).parent}) run "
              f"outside one: run it from the checkout's root, or pass --baselines-dir <checkout>/tests/baselines/"
              f"{args.profile} (and --figures-dir <checkout>/figures/{args.profile})", file=sys.stderr)
        return 2
    figures_dir = args.figures_dir or ROOT / "figures" / args.profile
    baselines_dir = args.baselines_dir or ROOT / "tests" / "baselines" / args.profile
    if args.update:
        try:
            written = update_baselines(args.profile, figures_dir, baselines_dir)
        except NothingToUpdate as exc:
            print(f"drillstring.checks: {exc}", file=sys.stderr)
            return 2
        for p, status in written:
            print(f"baseline {_shown(p)}: {status}")
        counts = {s: sum(1 for _, t in written if t == s) for s in ("changed", "new", "unchanged")}
        stale = sorted({p.stem for p in baselines_dir.glob("*.json")} - {p.stem for p, _ in written})
        print(f"{counts['changed']} changed, {counts['new']} new, {counts['unchanged']} unchanged"
              + (f"; baselines without a figure (kept): {', '.join(stale)}" if stale else ""))
        return 0
    if args.explain:
        for line in explain(args.profile, baselines_dir):
            print(line)
        return 0
    problems = check(args.profile, figures_dir, baselines_dir)
    if problems:
        print(f"FIGURE CHECKS FAILED ({len(problems)} problem(s)):", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
        return 1
    n = len(list(baselines_dir.glob("*.json")))
    print(f"figure checks passed: {n} figures match their baselines")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
