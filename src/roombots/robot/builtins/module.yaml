# Built-in robot: one Roombots module (three joints M0, M1, M2, all actuated).
format: roombots-robot/1
name: module
description: "One module: outer0 -M0- inner0 -M1- inner1 -M2- outer1, two cubes side by side."
modules: [M]
docks: []
