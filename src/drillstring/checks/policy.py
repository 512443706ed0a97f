"""The tolerance policy of the figure checks: which comparison decides each quantity of each figure.

Every quantity (a dotted key of a figure's JSON data) is given exactly one :class:`Rule` of
:data:`POLICY`: the first rule whose figure pattern and quantity pattern both match it (the patterns
are written not to overlap).  A quantity that no rule matches is an error (:class:`UnmatchedQuantity`),
never a silent default: a renamed or new key needs a rule saying how it is compared.

Linear and deterministic numbers depend on the platform only through round-off and are compared
tightly.  Time-domain results of the stick-slip / impact runs do not: the regularised friction and the
wall contact make those runs chaotic, so a different CPU, BLAS build or thread count moves a sample of
a time history, and indicators such as the severity index S, by about 10 % (README, "Known
limitation"); those are compared through what the figure claims (regime class, statistics over the
plotted window).  The baselines store the numbers only, so changing a tolerance never needs new
baselines.  ``python -m drillstring.checks --explain`` prints this policy as a table.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Mapping

#: the tight tolerance: ``|a - b| <= atol + rtol |b|`` per value
DEFAULT = {"rtol": 1e-6, "atol": 1e-9}
#: name prefix -> tight tolerance (first match wins); overrides DEFAULT for the rules of kind "tight"
TOLERANCES: dict[str, dict] = {}

SKIP_KEYS = {"metadata"}  # top-level keys of a figure's data that are not compared
# quantities that change from run to run without the results changing
VOLATILE = ("wall_time", "created", "code_version", "parameter_file", "elapsed")

S_ATOL = 0.15  # S of a chaotic run moves by ~10 % with round-off; 0.15 at S ~ 1 leaves a margin
INDICATOR_RTOL = 0.25  # 2.5 x the ~10 % round-off movement of the indicators of chaotic runs
MAX_FLIP_FRACTION = 0.1  # share of the cells of a map that may change class (rounded down)
SERIES = {"mean_rtol": 0.05, "spread_rtol": 0.25}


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
_MECH = r"mechanisms"
_NONLINEAR = "|".join([_TH, _MAPS, _PMAPS, _MC, _ID, _TB, _MECH])
#: the figure patterns by name, as ``--explain`` shows them
FIGURE_GROUPS = {"reduced runs": _REDUCED, "full runs": _FULL, "time histories": _TH, "maps": _MAPS,
                 "probability maps": _PMAPS, "Monte Carlo": _MC, "identification": _ID, "torque budget": _TB,
                 "mechanisms": _MECH,
                 "nonlinear figures": _NONLINEAR}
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
    Rule(_MAPS, r"severe", "class_grid", "severe cells of the map; cells within the S tolerance of the severity threshold may flip",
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
    # ------------------------------------------------------------ the locked-torsion classification of the map
    Rule(_MECH, r"points|rpm|wob_kN", "exact", "the map's grid and the re-run points' coordinates"),
    Rule(_MECH, r"flagged", "count", "map points with contact or backward whirl", {"total": "points", **_MAP_FLIPS}),
    Rule(_MECH, r"shares_from_(rest|orbit)\.[^.]+\.\w+", "fraction",
         "share of a band's flagged points in a class (one point of few changing class moves it much)", {"atol": 0.5}),
    Rule(_MECH, r"impact_severity_mean\.[^.]+", "indicator", "mean S the wall adds in a band: a chaotic indicator",
         {**_IND, "atol": S_ATOL}),
]


class UnmatchedQuantity(LookupError):
    """A quantity of a figure that no rule of the policy matches (a renamed or new key)."""


def tolerance(name: str) -> dict:
    """The tight tolerance of a figure (``TOLERANCES`` override, else ``DEFAULT``)."""
    for prefix, tol in TOLERANCES.items():
        if name.startswith(prefix):
            return tol
    return DEFAULT


def policy_for(name: str, key: str, policy: list[Rule] | None = None) -> Rule:
    """The rule that decides how quantity ``key`` of figure ``name`` is compared."""
    return rule_for(name, key, POLICY if policy is None else policy)[0]


def rule_for(name: str, key: str, policy: list[Rule]) -> tuple[Rule, re.Match]:
    """The first rule of ``policy`` matching ``key`` of figure ``name`` and its match of the key; raises
    :class:`UnmatchedQuantity` naming the key, the figure and how to add a rule when none does."""
    for rule in policy:
        m = rule.match(name, key)
        if m is not None:
            return rule, m
    raise UnmatchedQuantity(unmatched_message(name, key, policy))


def unmatched_message(name: str, key: str, policy: list[Rule]) -> str:
    """Why quantity ``key`` of figure ``name`` has no rule, and how to give it one."""
    covering = [r for r in policy if re.fullmatch(r.figures, name)]
    kinds = sorted({r.kind for r in policy})
    where = (f"the {len(covering)} rules for this figure (kinds {', '.join(sorted({r.kind for r in covering}))}) "
             f"match other quantities" if covering else "no rule names this figure")
    return (f"{name}: quantity {key!r} of the figure data {name}.json matches no rule of the figure-check policy "
            f"({where}; python -m drillstring.checks --explain lists every rule). A renamed or new quantity needs "
            f"a rule saying how it is compared: add Rule(<figure regex>, <quantity regex>, <kind>, <reason>) to "
            f"POLICY in drillstring/checks/policy.py, with a kind of {', '.join(kinds)}")


def _figures_label(pattern: str) -> str:
    """A figure pattern by the name of its group (:data:`FIGURE_GROUPS`), or two groups joined; else as is."""
    labels = {regex: label for label, regex in FIGURE_GROUPS.items()}
    if pattern in labels:
        return labels[pattern]
    for regex, label in labels.items():
        rest = pattern[len(regex) + 1:]
        if pattern.startswith(regex + "|") and rest in labels:
            return f"{label} | {labels[rest]}"
    return pattern


def tolerances_text() -> list[str]:
    """The tolerances shared by the rules, as ``--explain`` shows them."""
    overrides = ", ".join(f"{k}: {v}" for k, v in TOLERANCES.items()) or "none"
    return ["Tolerances shared by the rules:",
            f"  tight (DEFAULT): rtol={DEFAULT['rtol']}, atol={DEFAULT['atol']}; per-figure overrides: {overrides}",
            f"  S_ATOL={S_ATOL} (severity index), INDICATOR_RTOL={INDICATOR_RTOL}, "
            f"MAX_FLIP_FRACTION={MAX_FLIP_FRACTION} (cells or runs that may change class)",
            f"  SERIES: {', '.join(f'{k}={v}' for k, v in SERIES.items())}",
            "  severity threshold: the figure's severity_threshold, else analysis.severity_threshold of the "
            "model file; the analysed end of a run: analysis.steady_state_fraction of the model file"]


def table(policy: list[Rule] | None = None) -> list[str]:
    """The rules as text, for ``--explain``: the figure groups, then one line per rule (number, figures,
    quantities, kind with its parameters, reason) in the order the rules are tried."""
    policy = POLICY if policy is None else policy
    lines = ["Figure groups:"]
    lines += [f"  {label:<18} {regex}" for label, regex in FIGURE_GROUPS.items()]
    lines += ["", f"Rules ({len(policy)}; the first whose figures and quantities both match a quantity decides; "
                  "a quantity no rule matches is an error):",
              "  #\tfigures\tquantities\tkind (parameters)\treason"]
    for i, rule in enumerate(policy, 1):
        lines.append(f"  {i}\t{_figures_label(rule.figures)}\t{rule.keys}\t{describe(rule)}\t{rule.reason}")
    return lines


def describe(rule: Rule) -> str:
    """The kind of a rule with its parameters, as ``--explain`` shows it."""
    params = ", ".join(f"{k}={v}" for k, v in rule.params.items())
    return f"{rule.kind}{' (' + params + ')' if params else ''}"
