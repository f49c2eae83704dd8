"""The film's numerics on the seal face: one mesh, the Reynolds terms, the film's two cavitation
models and what a solved film's fields give.

Modules, in the order a solve uses them (each imports only ``fem.parameters``, ``fem.quantities``,
``fem.serial`` and its neighbours here: the film knows nothing of contact, rings or files):

- ``mesh``         structured periodic annulus (P1, curved P2), polar grid, elimination orders
- ``thickness``    film thickness h(r, θ) = h0 + β (r − r_i) + a cos(N θ)
- ``forms``        the Reynolds terms as scikit-fem forms
- ``pattern``      the sparsity pattern of a mesh's matrices, its solver blocks (once per mesh)
- ``assembly``     the Reynolds system assembled on one basis
- ``cavitation``   the Reynolds condition p >= p_cav as a bound-constrained QP (safeguarded PDAS)
- ``pressure``     the Reynolds pressure on one system: linear or cavitating interior
- ``transport``    the upwinded Couette transport of the film content (mass-conserving film)
- ``jfo``          mass-conserving cavitation (JFO / Elrod–Adams) as a complementarity problem
- ``nested``       first guess of the cavitated zone from coarser structured films
- ``coefficients`` load, centre of pressure, stiffness, damping, leakage, friction, k_nx3
- ``impedance``    the film's dynamic impedance Z(s): the exact linearisation of its state
- ``reduction``    vector fitting: a sampled Z(s) as a few stable internal states
"""
