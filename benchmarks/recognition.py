"""Seed 000's recogniser on rendered overhead views of the icub-toys scene
(640 x 480 RGB-D), printed: the time to recognise one view (segmentation,
SIFT, SLIC superpixels, the bag of mid-level features, TF-IDF voting) with
``--views`` stored views (every training view stored: novelty 1), and the
share of each stage.  Target: under 50 ms at 500 stored views.  Then
the caregiver's presentation in the simulated world (a toy put down on a
random side and simulated until it rests, ``settle`` = 1 s): its real-time
factor.

    python benchmarks/recognition.py [--views 500] [--queries 40]
"""

import argparse
import time

import numpy as np

from drake_curio.experiments.icub_toys.views import AREA_IN_IMAGE, TOYS, ToyViews
from drake_curio.learning.recognition import Recognizer, RecognizerConfig, segment


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--views", type=int, default=500)
    parser.add_argument("--queries", type=int, default=40)
    args = parser.parse_args()
    views, rng = ToyViews(), np.random.default_rng(0)
    config = RecognizerConfig(area=AREA_IN_IMAGE, novelty=1.0)
    recognizer = Recognizer(config)
    began = time.perf_counter()
    for k in range(args.views):
        toy = TOYS[k % len(TOYS)]
        recognizer.observe(*views.random_view(toy, rng), toy)
    print(f"{len(recognizer.views)} views stored in {time.perf_counter() - began:.0f} s (rendering included); "
          f"words: {len(recognizer.keypoint_words)} keypoint, {len(recognizer.colour_words)} colour, "
          f"{len(recognizer.mid_words)} mid-level")
    stages = {"segmentation": 0.0, "features (SIFT, SLIC)": 0.0, "bag": 0.0, "voting": 0.0}
    correct = 0
    for k in range(args.queries):
        toy = TOYS[k % len(TOYS)]
        colour, depth = views.random_view(toy, rng)
        t0 = time.perf_counter()
        segment(depth, config.height, config.max_height, config.area)
        t1 = time.perf_counter()
        elements = recognizer.elements(colour, depth)  # segments again, then the features
        t2 = time.perf_counter()
        bag = recognizer.bag(elements, grow=False)
        t3 = time.perf_counter()
        result = recognizer.recognise(bag)
        t4 = time.perf_counter()
        correct += result.b_m1 == toy
        stages["segmentation"] += t1 - t0
        stages["features (SIFT, SLIC)"] += (t2 - t1) - (t1 - t0)
        stages["bag"] += t3 - t2
        stages["voting"] += t4 - t3
    total = sum(stages.values())
    print(f"one view recognised in {1000 * total / args.queries:.1f} ms at {len(recognizer.views)} stored views "
          f"({correct} of {args.queries} held-out views right)")
    for stage, seconds in stages.items():
        print(f"  {stage:24s} {1000 * seconds / args.queries:6.1f} ms  {100 * seconds / total:4.0f} %")

    from drake_curio.experiments.icub_toys.world import IcubToysWorld

    world = IcubToysWorld()
    began, simulated = time.perf_counter(), world.context.get_time()
    for k in range(20):
        world.show(TOYS[k % len(TOYS)])
    wall, simulated = time.perf_counter() - began, world.context.get_time() - simulated
    print(f"caregiver presentations: {simulated:.0f} s simulated in {wall:.1f} s (real-time factor {simulated / wall:.1f}, "
          f"the overhead render included)")


if __name__ == "__main__":
    main()
