# A response set naming LS-DYNA files that do not exist in the fuzzer's folder.
model: {name: fuzz model, version: "1", description: seed for the responses harness}
units: {length: mm, time: ms, mass: kg, force: kN}
tests:
  lebarbe2012_hub_4.3ms:
    channels:
      impactor_force: {file: hub43/rcforc, format: lsdyna-rcforc, entity: "3",
                       component: x_force, sign: -1}
      chest_deflection:
        difference:
          - {file: hub43/nodout, format: lsdyna-nodout, entity: "81001", component: x_displacement}
          - {file: hub43/nodout, format: lsdyna-nodout, entity: "81002", component: x_displacement}
