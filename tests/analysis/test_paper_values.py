"""The endgame formula against the paper's Table 2 percentages."""

import unittest

import support  # noqa: F401  (import path)

from swarmforage_analysis import paper_values
from swarmforage_analysis.stats import endgame_improvement_pct

HALF_DURATION_STEP = 0.5 * 10 ** -paper_values.TABLE2_DURATION_DECIMALS  # 0.05 s
HALF_PERCENT_STEP = 0.5 * 10 ** -paper_values.TABLE2_PERCENT_DECIMALS    # 0.005 %


class EndgameTest(unittest.TestCase):
    def test_printed_durations_give_the_printed_percentages_within_rounding(self):
        """The durations are printed to 0.1 s: the formula over every duration that rounds to
        the printed ones must reach the printed percentage (to its 0.01 % rounding)."""
        for distribution, row in paper_values.TABLE2.items():
            gpfa, arpc, printed = row["gpfa_90_100"], row["arpc_90_100"], row["endgame_pct"]
            # (G - A) / G grows with G and falls with A: the extremes are two corners.
            low = endgame_improvement_pct(gpfa - HALF_DURATION_STEP, arpc + HALF_DURATION_STEP)
            high = endgame_improvement_pct(gpfa + HALF_DURATION_STEP, arpc - HALF_DURATION_STEP)
            self.assertLessEqual(low, printed + HALF_PERCENT_STEP, distribution)
            self.assertGreaterEqual(high, printed - HALF_PERCENT_STEP, distribution)
            self.assertAlmostEqual(endgame_improvement_pct(gpfa, arpc), printed, delta=0.015)

    def test_values_from_the_printed_durations(self):
        got = {d: round(endgame_improvement_pct(r["gpfa_90_100"], r["arpc_90_100"]), 2)
               for d, r in paper_values.TABLE2.items()}
        # Powerlaw is reproduced exactly; Cluster and Random land 0.01 % below the printed
        # 12.78 / 21.89, so the paper rounded its durations after computing the percentages.
        self.assertEqual(got, {"clustered": 12.77, "powerlaw": -31.79, "random": 21.88})

    def test_relative_to_arpc_would_not_match(self):
        """The other plausible formula, (G - A) / A, is far from every printed value."""
        for row in paper_values.TABLE2.values():
            other = (row["gpfa_90_100"] - row["arpc_90_100"]) / row["arpc_90_100"] * 100
            self.assertGreater(abs(other - row["endgame_pct"]), 1.0)


if __name__ == "__main__":
    unittest.main()
