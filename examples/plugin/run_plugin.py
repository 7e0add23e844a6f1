"""The example plugin from Python: python3 run_plugin.py PATH/libtvsolve_example_plugin.so"""

import sys

import tvsolve

plugins = tvsolve.load_plugin(sys.argv[1])  # a copy of the built-in set, with the plugin in it
result = tvsolve.run(problem="breathing-sphere", settings={"radius": 2.0, "omega": 3.0},
                     stepper="nri", tf=1.0, plugins=plugins)
print("breathing-sphere from Python:", result.summary.status, f"MSSRE {result.summary.mssre:.3e}")
sys.exit(0 if result.summary.status == "completed" else 1)
