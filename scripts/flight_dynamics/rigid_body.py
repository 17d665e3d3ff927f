"""A 6-DOF rigid-body helicopter fuselage as an FMI 2.0 Co-Simulation FMU (built with pythonfmu),
the partner of the flexrotor FMU in scripts/flight_dynamics_example.py.

Frames: the body frame is the rotor's non-rotating hub frame H of docs/conventions.md (x aft,
y starboard, z up along the shaft), centred at the c.g.; the earth frame E coincides with it at
the start (x aft of the initial heading, z up). The attitude is a unit quaternion (E from body).

Forces and moments, after the vehicle of src/trim/vehicle.rs (paper Table 2, `[vehicle]` of the
case file): the rotor hub loads (inputs, in H at the hub centre, `hub_height` above and
`cg_aft` / `cg_starboard` from the c.g.), weight, fuselage drag from the flat-plate area along the
relative wind, horizontal-tail lift (lift slope times the fuselage angle of attack, at `tail_aft`
behind the c.g.), and an ideal tail rotor: a side force at `tail_rotor_aft`, `tail_rotor_height`
that balances the yaw moment of the rest, rather than a tail rotor of its own (the lateral-directional
axis is not the subject of the example). Inertias are the BO-105's (Padfield, Helicopter Flight
Dynamics, 2nd ed., 2007, Table 4B.1: Ixx 1433, Iyy 4973, Izz 4099 kg m^2), the paper's rotor
being a BO-105-like one.

Outputs are what the rotor needs: airspeed, shaft tilt against the relative wind (alpha_s: +
forward, the free stream coming from above the disk; phi_s = 0, the side slip is not passed),
and the hub roll and pitch rates p_hub, q_hub about +x_H and +y_H.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

GRAVITY = 9.80665

STATE = ["u", "v", "w", "p", "q", "r", "q0", "q1", "q2", "q3", "x", "y", "z"]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def rotate(qt, v):
    """v from the body frame to the earth frame by the unit quaternion qt = (w, x, y, z)."""
    w, x, y, z = qt
    t = [2.0 * (y * v[2] - z * v[1]), 2.0 * (z * v[0] - x * v[2]), 2.0 * (x * v[1] - y * v[0])]
    return [v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2], v[2] + w * t[2] + x * t[1] - y * t[0]]


def rotate_back(qt, v):
    """v from the earth frame to the body frame."""
    return rotate((qt[0], -qt[1], -qt[2], -qt[3]), v)


class RigidBody6DOF(Fmi2Slave):
    """Fuselage of the flexrotor example: hub loads in, airspeed, shaft tilt and hub rates out."""

    author = "flexrotor"
    description = "6-DOF rigid-body helicopter fuselage (hub frame axes), partner of the flexrotor FMU"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.mass = 25799.7 / GRAVITY
        self.ixx, self.iyy, self.izz = 1433.0, 4973.0, 4099.0
        self.hub_height, self.cg_aft, self.cg_starboard = 0.987552, 0.0, 0.0
        self.flat_plate_area, self.density = 0.765967, 1.225
        self.tail_aft, self.tail_area, self.tail_lift_offset, self.tail_lift_slope = 4.69087, 0.842563, 0.0, 6.0
        self.tail_rotor_aft, self.tail_rotor_height = 5.92531, 0.987552
        self.initial_airspeed, self.initial_alpha_s, self.initial_phi_s = 0.0, 0.0, 0.0
        for name in ["mass", "ixx", "iyy", "izz", "hub_height", "cg_aft", "cg_starboard", "flat_plate_area", "density",
                     "tail_aft", "tail_area", "tail_lift_offset", "tail_lift_slope", "tail_rotor_aft", "tail_rotor_height",
                     "initial_airspeed", "initial_alpha_s", "initial_phi_s"]:
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.hub = [0.0] * 6
        for k, name in enumerate(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]):
            setattr(self, "hub_" + name, 0.0)
            self.register_variable(Real("hub_" + name, causality=Fmi2Causality.input))
        self.state = [0.0] * len(STATE)
        self.state[6] = 1.0
        for name in STATE + ["pitch", "roll"]:
            setattr(self, name, 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.output))
        self.airspeed = self.alpha_s = self.phi_s = self.p_hub = self.q_hub = 0.0
        for name in ["airspeed", "alpha_s", "phi_s", "p_hub", "q_hub"]:
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        """Level flight at the initial airspeed with the trim's shaft tilts: the attitude of
        src/trim/vehicle.rs `hub_to_wind`, a rotation by -alpha_s about y (a positive one, with x
        aft and z up, pitches the nose up) after one by -phi_s about x."""
        a, f = self.initial_alpha_s, self.initial_phi_s
        ca, sa, cf, sf = math.cos(0.5 * a), -math.sin(0.5 * a), math.cos(0.5 * f), -math.sin(0.5 * f)
        self.state[6:10] = [ca * cf, ca * sf, sa * cf, -sa * sf]
        self.state[0:3] = rotate_back(self.state[6:10], [-self.initial_airspeed, 0.0, 0.0])
        self.publish()

    def loads(self, s):
        """Total force and moment about the c.g. (body frame) at state s."""
        vel, omega, qt = s[0:3], s[3:6], s[6:10]
        stream = [-c for c in vel]
        speed = math.sqrt(sum(c * c for c in stream))
        dyn = 0.5 * self.density * speed * speed
        force = [self.hub_Fx, self.hub_Fy, self.hub_Fz]
        hub_at = [-self.cg_aft, -self.cg_starboard, self.hub_height]
        moment = [m + c for m, c in zip([self.hub_Mx, self.hub_My, self.hub_Mz], cross(hub_at, force))]
        if speed > 0.0:
            drag = [dyn * self.flat_plate_area * c / speed for c in stream]
            force = [f + d for f, d in zip(force, drag)]
            attack = math.atan2(stream[2], stream[0])
            lift = dyn * self.tail_area * (self.tail_lift_offset + self.tail_lift_slope * attack)
            # Lift normal to the relative wind in the x-z plane, up for a positive attack.
            lift_dir = [-stream[2] / math.hypot(stream[0], stream[2]), 0.0, stream[0] / math.hypot(stream[0], stream[2])]
            tail = [lift * c for c in lift_dir]
            force = [f + t for f, t in zip(force, tail)]
            moment = [m + t for m, t in zip(moment, cross([self.tail_aft, 0.0, 0.0], tail))]
        # The ideal tail rotor: a side force whose moment cancels the yaw moment so far.
        side = -moment[2] / self.tail_rotor_aft
        tail_rotor = [0.0, side, 0.0]
        force = [f + t for f, t in zip(force, tail_rotor)]
        moment = [m + t for m, t in zip(moment, cross([self.tail_rotor_aft, 0.0, self.tail_rotor_height], tail_rotor))]
        weight = rotate_back(qt, [0.0, 0.0, -self.mass * GRAVITY])
        force = [f + g for f, g in zip(force, weight)]
        return force, moment

    def derivatives(self, s):
        vel, omega, qt = s[0:3], s[3:6], s[6:10]
        force, moment = self.loads(s)
        coriolis = cross(omega, vel)
        dvel = [force[k] / self.mass - coriolis[k] for k in range(3)]
        inertia = [self.ixx, self.iyy, self.izz]
        h = [inertia[k] * omega[k] for k in range(3)]
        gyro = cross(omega, h)
        domega = [(moment[k] - gyro[k]) / inertia[k] for k in range(3)]
        w, x, y, z = qt
        p, q, r = omega
        dq = [0.5 * (-x * p - y * q - z * r), 0.5 * (w * p + y * r - z * q), 0.5 * (w * q + z * p - x * r), 0.5 * (w * r + x * q - y * p)]
        dpos = rotate(qt, vel)
        return dvel + domega + dq + dpos

    def do_step(self, current_time, step_size):
        """One RK4 step with the hub loads held over the step."""
        s = self.state
        k1 = self.derivatives(s)
        k2 = self.derivatives([a + 0.5 * step_size * b for a, b in zip(s, k1)])
        k3 = self.derivatives([a + 0.5 * step_size * b for a, b in zip(s, k2)])
        k4 = self.derivatives([a + step_size * b for a, b in zip(s, k3)])
        s = [a + step_size / 6.0 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]
        norm = math.sqrt(sum(c * c for c in s[6:10]))
        s[6:10] = [c / norm for c in s[6:10]]
        self.state = s
        self.publish()
        return True

    def publish(self):
        for name, value in zip(STATE, self.state):
            setattr(self, name, value)
        w, x, y, z = self.state[6:10]
        # Nose-up pitch (about +y) and starboard-up roll (about +x) against the earth frame, rad.
        self.pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - z * x))))
        self.roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
        stream = [-c for c in self.state[0:3]]
        self.airspeed = math.hypot(stream[0], stream[2])
        # The free stream comes down through the disk (stream z < 0) for a forward shaft tilt.
        self.alpha_s = math.atan2(-stream[2], stream[0]) if self.airspeed > 0.0 else 0.0
        self.phi_s = 0.0
        self.p_hub, self.q_hub = self.state[3], self.state[4]
