"""The partner FMU of the SSP test, built with pythonfmu: a rigid body pitching about the
hub's y axis under the rotor's hub pitch moment, I dq/dt = My - c q, integrated exactly over
each step with My held. Outputs the pitch rate q (rad/s) that the rotor takes as q_hub."""
import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Body(Fmi2Slave):
    author = "flexrotor tests"
    description = "Rigid body pitching under the rotor hub moment"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.My = 0.0
        self.q = 0.0
        self.inertia = 5000.0
        self.damping = 20000.0
        self.register_variable(Real("My", causality=Fmi2Causality.input, start=0.0))
        self.register_variable(Real("q", causality=Fmi2Causality.output))
        self.register_variable(Real("inertia", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed, start=5000.0))
        self.register_variable(Real("damping", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed, start=20000.0))

    def do_step(self, current_time, step_size):
        rate = self.damping / self.inertia
        steady = self.My / self.damping
        self.q = steady + (self.q - steady) * math.exp(-rate * step_size)
        return True
