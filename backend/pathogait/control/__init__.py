"""The paper's controller: the gait constraints (:mod:`.constraints`), the sliding-mode law (:mod:`.sliding_mode`)
and what the muscles deliver of its torque (:mod:`.actuation`)."""
