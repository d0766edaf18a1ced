# A response set (docs/responses-format.md), written by biofid: rate it with
# biofid rate --responses responses --out OUT
model:
  name: biofid
  version: "0.1.0"
  description: biofid's reduced-order human body model (built-in solver); parameter set am50-calibrated; exported by `biofid run --export-responses`
format: iso-mme
tests:
  lebarbe2012_hub_4.3ms:
    file: lebarbe2012_hub_4_3ms
    channels:
      impactor_force: {entity: impactor_force}
      chest_deflection: {entity: chest_deflection}
  lebarbe2012_hub_6.7ms:
    file: lebarbe2012_hub_6_7ms
    channels:
      impactor_force: {entity: impactor_force}
      chest_deflection: {entity: chest_deflection}
