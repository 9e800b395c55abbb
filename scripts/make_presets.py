#!/usr/bin/env python3
"""Writes the shipped designs under assets/designs/ and calibrates Designs 2-4.

The paper gives no dimensions. Every dimension below is a plausible stock size;
only the strut's lever arm on each wing (its attachment position along the wing)
is tuned, by bisection on the flapping eigenfrequency of the paper's
two-halves PRB model (`ringwing modal --model paper`), so that Designs 2, 3
and 4 land on the paper's Table 1 FE column (22.58, 21.88, 26.26 Hz). Rerun from the repository root:

    python3 scripts/make_presets.py

It builds the release binary and rewrites the five preset files.
"""
import json, math, subprocess
steel = {"name": "spring steel (hardened C75S); yield_strength is the fatigue design limit", "youngs_modulus": 210e9, "density": 7850.0, "poissons_ratio": 0.3, "yield_strength": 600e6}
carbon = {"name": "pultruded unidirectional carbon rod", "youngs_modulus": 150e9, "density": 1550.0, "poissons_ratio": 0.3, "yield_strength": 1.6e9}
pet = {"name": "PET film (Mylar)", "youngs_modulus": 4.5e9, "density": 1390.0, "poissons_ratio": 0.38, "yield_strength": 150e6}
R = 0.015
RING_T = 0.00015
def base(name, desc):
    return {
      "schema_version": 1, "name": name, "description": desc,
      "ring": {"radius": R, "thickness": RING_T, "width": 0.005, "material": steel},
      "wing_hinge": {"length": 0.003, "thickness": 25e-6, "width": 0.002, "material": steel},
      "strut_hinge": {"length": 0.002, "thickness": 25e-6, "width": 0.002, "material": steel},
      "wing": {"span": 0.035, "chord": 0.02, "spar": {"diameter": 0.001, "material": carbon},
               "membrane": {"thickness": 50e-6, "material": pet}, "centre_of_pressure_fraction": 0.7, "segments": 1},
      "strut": {"diameter": 0.0005, "material": carbon},
      "wings": [], "struts": [],
      "actuator": {"mass": 0.0015, "force_amplitude": 0.3, "drive_frequency_hz": None, "waveform": "sine"},
      "aerodynamics": {"damping_coefficient": 0.0025},
      "options": {"plane_strain_hinges": False},
    }
def vertical_strut_angle(hinge_angle, lever, side, lower):
    # ring angle below/above the hinge where a vertical strut meets a wing point `lever` outboard
    x = R*math.cos(hinge_angle) + side*lever
    a = math.acos(max(-1,min(1,x/R)))
    return -a if lower else a
def mount(angle, side, root="hinged"):
    return {"ring_angle": angle, "side": side, "root": root}
def wingend(w, pos): return {"on": "wing", "wing": w, "position": pos, "offset": 0.0}
def ringend(a): return {"on": "ring", "angle": a}

def write(lever):
    d60 = math.radians(60); d120 = math.radians(120)
    out = {}
    # ring
    r = base("Bare free ring", "The ring alone (no wings, struts or actuator mass) for verification against Hoppe's and Roark's thin-ring formulas: R = 15 mm, strip 5 mm x 0.2 mm spring steel, the worked example of docs/model.md §2. The wing, hinge and strut sections are unused.")
    r["ring"]["thickness"] = 0.0002; r["actuator"]["mass"] = 0.0; r["actuator"]["force_amplitude"] = 0.1
    r["aerodynamics"]["damping_coefficient"] = 0.0
    out["ring"] = r
    d1 = base("Design 1: flexible wings", "The paper's Design 1 (Fig. 2): two wings formed by bending beams clamped to the top of the ring (on R1), driven by the solenoid across the vertical diameter. The paper gives no dimensions; these are plausible stock sizes (15 mm spring-steel ring, 35 mm wings on 0.3 mm carbon spars, 1.5 g solenoid). Each wing is 12 pseudo-rigid-body segments. The mode the actuator drives hardest is the ring's own (about 180 Hz), where the wings barely move and the drag hardly damps it; the preset therefore drives at the first symmetric wing-bending mode (92.2 Hz), where the wings flap, but only by about a degree: as the paper found, this design does not convey enough power to the wings.")
    d1["wing"]["spar"]["diameter"] = 0.0003; d1["wing"]["segments"] = 12
    d1["actuator"]["drive_frequency_hz"] = 92.2
    d1["wings"] = [mount(math.pi/2, "right", "clamped"), mount(math.pi/2, "left", "clamped")]
    out["design1"] = d1
    def strut_design(n, title, desc):
        d = base(title, desc)
        return d
    d2 = base("Design 2: two wings, struts to the ring", "The paper's Design 2 (Fig. 3): two wings hinged on the upper half of the ring, each driven by a strut from the lower half. " + "The paper gives no dimensions. These are plausible ones: a 10 cm wing span (35 mm wings on a 30 mm ring), a spring-steel ring (R 15 mm, strip 5 mm x 0.15 mm) and flexure hinges (25 um thick; 3 mm long at the wing root, 2 mm at the strut ends), 1 mm carbon spars with a 50 um PET membrane, 0.5 mm carbon struts and a 1.5 g solenoid. Only the strut's attachment on the wing (its lever arm about the wing hinge, the designer's main tuning handle) was then tuned, by bisection, so that the flapping eigenfrequency of the paper's two-halves PRB model lands on the paper's Table 1 FE value of 22.58 Hz; the struts are vertical at rest. The default attached-ring PRB model, which sees where the hinges and struts attach, gives 21.77 Hz and the beam model 21.74 Hz.")
    L = lever[2]
    d2["wings"] = [mount(d60, "right"), mount(d120, "left")]
    d2["struts"] = [{"from": ringend(vertical_strut_angle(d60, L, 1, True)), "to": wingend(0, L)},
                    {"from": ringend(vertical_strut_angle(d120, L, -1, True)), "to": wingend(1, L)}]
    out["design2"] = d2
    d3 = base("Design 3: four wings, struts to the ring", "The paper's Design 3 (Fig. 4): Design 2 doubled, four wings, the upper pair driven by struts from the lower ring half and the lower pair by struts from the upper half (the struts cross). " + "The paper gives no dimensions. These are plausible ones: a 10 cm wing span (35 mm wings on a 30 mm ring), a spring-steel ring (R 15 mm, strip 5 mm x 0.15 mm) and flexure hinges (25 um thick; 3 mm long at the wing root, 2 mm at the strut ends), 1 mm carbon spars with a 50 um PET membrane, 0.5 mm carbon struts and a 1.5 g solenoid. Only the strut's attachment on the wing (its lever arm about the wing hinge, the designer's main tuning handle) was then tuned, by bisection, so that the flapping eigenfrequency of the paper's two-halves PRB model lands on the paper's Table 1 FE value of 21.88 Hz; the struts are vertical at rest. The default attached-ring PRB model, which sees where the hinges and struts attach, gives 22.65 Hz and the beam model 22.63 Hz.")
    L = lever[3]
    d3["wings"] = [mount(d60, "right"), mount(d120, "left"), mount(-d60, "right"), mount(-d120, "left")]
    d3["struts"] = [{"from": ringend(vertical_strut_angle(d60, L, 1, True)), "to": wingend(0, L)},
                    {"from": ringend(vertical_strut_angle(d120, L, -1, True)), "to": wingend(1, L)},
                    {"from": ringend(vertical_strut_angle(-d60, L, 1, False)), "to": wingend(2, L)},
                    {"from": ringend(vertical_strut_angle(-d120, L, -1, False)), "to": wingend(3, L)}]
    out["design3"] = d3
    d4 = base("Design 4: four wings, struts between wings", "The paper's Design 4 (Fig. 5): Design 3 with two struts removed; each remaining strut joins an upper wing to the lower wing below it. " + "The paper gives no dimensions. These are plausible ones: a 10 cm wing span (35 mm wings on a 30 mm ring), a spring-steel ring (R 15 mm, strip 5 mm x 0.15 mm) and flexure hinges (25 um thick; 3 mm long at the wing root, 2 mm at the strut ends), 1 mm carbon spars with a 50 um PET membrane, 0.5 mm carbon struts and a 1.5 g solenoid. Only the strut's attachment on the wing (its lever arm about the wing hinge, the designer's main tuning handle) was then tuned, by bisection, so that the flapping eigenfrequency of the paper's two-halves PRB model lands on the paper's Table 1 FE value of 26.26 Hz; the struts are vertical at rest. The default attached-ring PRB model, which sees where the hinges and struts attach, gives 21.40 Hz and the beam model 21.37 Hz.")
    L = lever[4]
    d4["wings"] = [mount(d60, "right"), mount(d120, "left"), mount(-d60, "right"), mount(-d120, "left")]
    d4["struts"] = [{"from": wingend(2, L), "to": wingend(0, L)}, {"from": wingend(3, L), "to": wingend(1, L)}]
    out["design4"] = d4
    for k, v in out.items():
        json.dump(v, open(f"assets/designs/{k}.json", "w"), indent=2)
        open(f"assets/designs/{k}.json", "a").write("\n")


TARGETS = {2: 22.58, 3: 21.88, 4: 26.26}


def flapping_hz(design, lever):
    write(lever)
    out = subprocess.run(["target/release/ringwing", "modal", f"assets/designs/design{design}.json", "--json", "--model", "paper"],
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)["flapping_frequency_hz"]


def main():
    subprocess.run(["cargo", "build", "--release", "--quiet"], check=True)
    lever = {2: 0.001, 3: 0.001, 4: 0.001}
    for d in (2, 3, 4):
        lo, hi = 0.0002, 0.004
        for _ in range(40):
            lever[d] = 0.5 * (lo + hi)
            if flapping_hz(d, lever) > TARGETS[d]:
                hi = lever[d]
            else:
                lo = lever[d]
        lever[d] = round(0.5 * (lo + hi), 7)
        print(f"design{d}: lever arm {lever[d] * 1e3:.4f} mm -> {flapping_hz(d, lever):.4f} Hz (target {TARGETS[d]} Hz)")
    write(lever)


if __name__ == "__main__":
    main()
