#!/usr/bin/env python3
"""Seed 000's answer (issue 13): d_cl against the mean solid fraction (Fig. 5)
and the relaxation distance (Fig. 6), V against inverse-V velocities (Fig. 3),
and its dependence on box and grid (dsmcparcel.campaign).

    studies/cluster_campaign.py                     # the whole campaign (resumable)
    studies/cluster_campaign.py --np 2              # each run on 2 ranks
    studies/cluster_campaign.py --jobs 2            # two serial runs at a time
    studies/cluster_campaign.py --sizes d61um,d200um --fractions 0.002,0.004
    studies/cluster_campaign.py --analyse           # only (re)write the results

Runs go to run/cluster_campaign/ (not committed), results to
studies/results/cluster_campaign/ (committed).  Interrupted, it resumes:
finished runs are skipped, unfinished ones continue from their latest
complete write.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from dsmcparcel.campaign_study import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
