# %% [markdown]
# # cmotion in a notebook
#
# A photo of a person animated with someone else's walk, scored against the
# truth, and a clip's missing frames repaired, all in numpy arrays. Each
# `# %%` is a cell (Jupyter, VS Code and Spyder run them as such); run as a
# script it writes its pictures beside itself, or into $CMOTION_NOTEBOOK_OUT.
# Needs `make python` and PYTHONPATH=build/python.

# %%
import os

import matplotlib

if not os.environ.get("DISPLAY"):
    matplotlib.use("Agg")  # no screen: pictures to files
import matplotlib.pyplot as plt
import numpy as np

import cmotion

out = os.environ.get("CMOTION_NOTEBOOK_OUT", os.path.dirname(os.path.abspath(__file__)))

# %% [markdown]
# The figure generator gives a photo with its truth: the stocky figure
# walking as the adult's walk moves it, and the adult's walk as the reference.

# %%
truth = cmotion.synth("walk", "stocky", frames=12, size="240x200", root_from="adult", travel=0.5)
reference = cmotion.synth("walk", "adult", frames=12, size="240x200", travel=0.5,
                          background="plain")
photo, photo_mask = truth.frames[0], truth.masks[0]

# %% [markdown]
# Animate the photo: `result.frames` is N×H×W×4 (BGRA), `result.report` the
# run.json the command line would write.

# %%
result = cmotion.animate(photo, photo_mask, reference=reference)
print(len(result), "frames;", "start distance",
      round(result.report["pose_match"]["start_distance"], 3))


def show(frames, title, path):
    """A row of frames (BGR or BGRA) with matplotlib."""
    picks = np.linspace(0, len(frames) - 1, 6).astype(int)
    fig, axes = plt.subplots(1, len(picks), figsize=(2 * len(picks), 2.2))
    for ax, k in zip(axes, picks):
        ax.imshow(frames[k][..., 2::-1])  # BGR to RGB
        ax.set_title(f"frame {k}", fontsize=8)
        ax.axis("off")
    fig.suptitle(title)
    fig.savefig(path, dpi=80)
    plt.close(fig)


show(result.frames, "the photo animated with the adult's walk", os.path.join(out, "animated.png"))

# %% [markdown]
# Score it against the truth, frame 0 (the photo itself) left out.

# %%
scores = cmotion.evaluate(result.masks[1:], truth.masks[1:])
print("mean IoU", round(scores["mean"]["iou"], 3))
assert scores["mean"]["iou"] > 0.7

# %% [markdown]
# Repair: frames 5-7 of the truth go missing (None); fill them in with the
# adult's walk and score the filled frames.

# %%
frames = [None if 5 <= k <= 7 else f for k, f in enumerate(truth.frames)]
masks = [None if 5 <= k <= 7 else m for k, m in enumerate(truth.masks)]
repaired = cmotion.repair(frames, masks, missing="5-7", reference=reference)
gap = cmotion.evaluate(repaired.masks[5:8], truth.masks[5:8])
print("repaired frames' IoU", round(gap["mean"]["iou"], 3))
show(repaired.frames, "frames 5-7 repaired", os.path.join(out, "repaired.png"))
