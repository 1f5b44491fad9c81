"""Numbers published in the ARPC paper (/work/shared/paper/arpc-paper.tex), in one place.

Nothing here is computed: these are the printed values, used beside our own results.
"""

# Table 1: the experimental configurations (all: 16 robots, 50 runs per setup).
PAPER_ROBOTS = 16
PAPER_RUNS_PER_SETUP = 50
EXP1_ARENA_SIZE_M = 14.0
EXP1_RESOURCE_COUNTS = (16, 32, 48, 64, 80)
EXP2_ARENA_SIZE_M = 14.0
EXP2_RESOURCE_COUNT = 48
EXP3_ARENA_SIZES_M = (8.0, 10.0, 12.0, 14.0, 16.0)
EXP3_RESOURCE_COUNT = 48
EXP3_DISTRIBUTION = "random"

# Significance levels of the paper's stars (§6): p < threshold -> label; otherwise "-".
SIGNIFICANCE_LEVELS = ((0.001, "***"), (0.01, "**"), (0.05, "*"))
NOT_SIGNIFICANT = "-"

# The paper's row label for each store distribution name.
PAPER_DISTRIBUTION_LABELS = {"clustered": "Cluster", "powerlaw": "Powerlaw", "random": "Random"}

# Table 2: duration of the final collection phases (s), and the printed endgame improvement
# (GPFA_90->100 - ARPC_90->100) / GPFA_90->100 * 100 %. Keyed by store distribution name.
TABLE2 = {
    "clustered": {"gpfa_80_90": 394.0, "arpc_80_90": 269.3,
                  "gpfa_90_100": 680.7, "arpc_90_100": 593.8, "endgame_pct": 12.78},
    "powerlaw": {"gpfa_80_90": 313.7, "arpc_80_90": 276.9,
                 "gpfa_90_100": 774.8, "arpc_90_100": 1021.1, "endgame_pct": -31.79},
    "random": {"gpfa_80_90": 298.6, "arpc_80_90": 284.0,
               "gpfa_90_100": 900.8, "arpc_90_100": 703.7, "endgame_pct": 21.89},
}
# Table 2's durations are printed to 0.1 s and the percentages to 0.01 %.
TABLE2_DURATION_DECIMALS = 1
TABLE2_PERCENT_DECIMALS = 2

# Exp III (§6.3): extra completion time per 2x2 m increase of the arena side (s). CPFA: not published.
EXP3_SLOPE_PER_2M_STEP_S = {"arpc": 404.0, "gpfa": 519.0}
EXP3_STEP_M = 2.0

# Earlier work quoted in §6.2: GPFA's improvement over CPFA in 80->90 % and 90->100 %.
GPFA_OVER_CPFA_IMPROVEMENT_PCT = {"80_90": 49.0, "90_100": 35.0}
