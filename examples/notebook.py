"""gyrophase from Python: the stationary speeds over the filter's T4 into a DataFrame, and a
portrait figure shown with matplotlib. Run with the module on the path, e.g.
    PYTHONPATH=build/release/src/python python3 examples/notebook.py
(pandas and matplotlib: Debian's python3-pandas, python3-matplotlib)."""

import numpy as np
import pandas as pd
import matplotlib.pyplot as plt

import gyrophase

scene = gyrophase.Scene.from_toml("assets/scenes/filter_stationary.toml")

# Spin-up speeds over T4: one row per stationary speed.
rows = []
for t4 in np.linspace(0.01, 0.04, 31):
    result = gyrophase.spinup(scene.with_values({"suspension.filter.T4": float(t4)}))
    for speed in result["speeds"]:
        rows.append({"T4": t4, "omega": speed["omega"], "stability": speed["stability"]})
speeds = pd.DataFrame(rows)
print(speeds[speeds.stability == "stable"])

# A simulation's columns go into a DataFrame in one call.
history = pd.DataFrame(gyrophase.simulate(scene, t_end=20.0, dt=0.1))
print(history.describe())

# The portrait as an RGBA array.
plt.imshow(gyrophase.figure(scene, "portrait", dpi=150))
plt.axis("off")
plt.show()
