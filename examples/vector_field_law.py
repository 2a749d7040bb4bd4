#!/usr/bin/env python3
"""A guidance law written in Python, flown against the built-in NMPC on the same drive.

The law is Lyapunov vector field guidance (Frew, Lawrence, Morris 2008) on the UAV's fused track:
the field's velocity relative to the car, plus the car's estimated velocity, gives the desired
ground velocity; its heading is tracked by a proportional turn-rate command with the field's own
turn rate fed forward, and its magnitude is the airspeed command. The UAVs space themselves
round the circle by speeding up when the gap ahead is the larger one (their partners' states
come with the observation). The built-in `lvfg` is the
C++ version of the same idea; this one shows what a law sees (docs/python.md) and how it is
flown (standoff.run(laws=...)).

Usage: PYTHONPATH=build/python python3 examples/vector_field_law.py [--duration S] [--seed N]
       [--net FILE] [--out DIR]
"""
import argparse
import math

import standoff

STANDOFF_M = 500.0  # standoff.r_d
NOMINAL_SPEED = 40.0  # uav.v0: u_v is the commanded airspeed, m/s
SPEED_RANGE = 10.0  # uav.vmax: |u_v - v0| <= vmax
HEADING_GAIN = 1.0  # 1/s, turn-rate command per radian of heading error
PHASE_GAIN = 0.05  # 1/s, relative speed per metre of arc of spacing error


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


class VectorFieldLaw:
    """One instance per chase: it remembers each UAV's last desired heading (for the feedforward)."""

    def __init__(self, standoff_m=STANDOFF_M, speed=NOMINAL_SPEED, gain=HEADING_GAIN,
                 phase_gain=PHASE_GAIN):
        self.rd = standoff_m
        self.speed = speed
        self.gain = gain
        self.phase_gain = phase_gain
        self.last_heading = {}  # slot -> (t, desired heading)

    def spacing_speed(self, observation):
        """v0 plus a correction that evens out the gaps ahead of and behind this UAV."""
        track = observation["track"]
        if not observation["partners"]:
            return self.speed

        def phase(state):
            return math.atan2(state[1] - track["y"], state[0] - track["x"])

        mine = phase(observation["state"])
        # Counter-clockwise angle from this UAV to each partner, in (0, 2 pi).
        ahead = [(phase(p["state"]) - mine) % (2 * math.pi) for p in observation["partners"]]
        gap_ahead, gap_behind = min(ahead), 2 * math.pi - max(ahead)
        correction = self.phase_gain * self.rd * (gap_ahead - gap_behind) / 2
        return self.speed + min(max(correction, -SPEED_RANGE), SPEED_RANGE)

    def desired_velocity(self, observation):
        x, y = observation["state"][0], observation["state"][1]
        track = observation["track"]
        dx, dy = x - track["x"], y - track["y"]
        r = max(math.hypot(dx, dy), 1.0)
        r2, rd2 = r * r, self.rd * self.rd
        scale = -self.spacing_speed(observation) / (r * (r2 + rd2))
        # Converges onto the circle of radius rd, counter-clockwise, at speed v0 relative to the car.
        vx = scale * ((r2 - rd2) * dx + 2 * r * self.rd * dy)
        vy = scale * ((r2 - rd2) * dy - 2 * r * self.rd * dx)
        return vx + track["vx"], vy + track["vy"]

    def __call__(self, observation):
        if observation["track"] is None:  # no estimate yet: fly on
            return (self.speed, 0.0)
        psi = observation["state"][2]
        vx, vy = self.desired_velocity(observation)
        heading = math.atan2(vy, vx)
        slot, t = observation["slot"], observation["t"]
        feedforward = 0.0
        if slot in self.last_heading and t > self.last_heading[slot][0]:
            last_t, last = self.last_heading[slot]
            feedforward = wrap(heading - last) / (t - last_t)
        self.last_heading[slot] = (t, heading)
        u_omega = feedforward + self.gain * wrap(heading - psi)
        u_v = min(max(math.hypot(vx, vy), self.speed - SPEED_RANGE), self.speed + SPEED_RANGE)
        return (u_v, u_omega)  # the aircraft saturates |u_omega| <= uav.wmax itself


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--net", help="a SUMO .net.xml (default: the bundled network)")
    parser.add_argument("--out", help="write the run folder there")
    args = parser.parse_args()
    summary = standoff.run(net=args.net, seed=args.seed, duration=args.duration,
                           guidance=["nmpc"], laws={"python_lvfg": VectorFieldLaw()},
                           out=args.out)
    print(f"{'law':<12} {'standoff error, mean m':>22} {'phase error, mean deg':>22}")
    for name, metrics in summary["guidance"].items():
        print(f"{name:<12} {metrics['mean_standoff_error_m']:>22.2f} "
              f"{metrics['mean_phase_error_deg']:>22.2f}")


if __name__ == "__main__":
    main()
