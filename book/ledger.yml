# Every numbered item of chapters 1-3 of the notes and where the book checks it (ledger), and
# the book's own results beyond the notes (book): each by the label of its displayed equation,
# with the references it follows.
# Checked by tests/test_ledger.py. marker: the first line of the code cell(s) of `chapter`
# (book/<chapter>.ipynb) that check the item; null for not applicable. see: for an item that
# prints another item's error, the item whose errata record covers it.
ledger:
- item: (1.1)
  status: definition
  chapter: slam_problem
  marker: '# notes: definition 1.1, (1.1)'
  note: Motion equation x_k = f(x_{k-1}, u_k, w_k), stated symbolically.
- item: (1.2)
  status: erratum
  chapter: slam_problem
  marker: '# notes: (1.2) -- the noise named v_{k,i} in the text that follows it'
  note: Observation equation z_{k,j} = h(y_j, x_k, v_{k,j}); the equation is right, the sentence after
    it names the noise v_{k,i}.
- item: (1.3)
  status: definition
  chapter: slam_problem
  marker: '# notes: (1.3), (1.4), (1.5)'
  note: Planar pose [x_1, x_2, theta]^T.
- item: (1.4)
  status: definition
  chapter: slam_problem
  marker: '# notes: (1.3), (1.4), (1.5)'
  note: 'Input: increments of position and heading.'
- item: (1.5)
  status: verified
  chapter: slam_problem
  marker: '# notes: (1.5) -- "a simple linear relation"'
  note: Additive motion model; linear with identity Jacobians. Increments are in the world frame (a modelling
    choice; the package uses the body-frame model).
- item: (1.6)
  status: definition
  chapter: slam_problem
  marker: '# notes: (1.6)'
  note: 'Landmark, position and observation vectors; x_k has two components here and three in (1.3): a
    notation inconsistency, not an error.'
- item: (1.7)
  status: erratum
  chapter: slam_problem
  marker: '# notes: (1.7) -- the printed bearing fails, atan2 passes'
  note: Range right; the bearing arctan of a ratio loses the quadrant (atan2 needed).
- item: (1.8)
  status: definition
  chapter: slam_problem
  marker: '# notes: definition 1.3, (1.8)'
  note: The SLAM equations collected over all steps and observed pairs.
- item: (2.1)
  status: erratum
  chapter: vectors
  marker: '# notes: (2.1) -- as printed, against (2.2)'
  note: 'u_s printed for u_x (a slip or a misreading: cannot tell).'
- item: (2.2)
  status: definition
  chapter: vectors
  marker: '# notes: (2.2)'
  note: Coordinate column of a vector.
- item: (2.3)
  status: verified
  chapter: vectors
  marker: '# notes: (2.3)'
  note: u = u^T e = e^T u.
- item: (2.4)
  status: verified
  chapter: vectors
  marker: '# notes: (2.4)'
  note: Coordinates as dot products with an orthonormal basis.
- item: (2.5)
  status: verified
  chapter: vectors
  marker: '# notes: definition 2.1, (2.5)'
  note: Cross-product matrix derived as a Jacobian; matches as printed.
- item: (2.6)
  status: verified
  chapter: vectors
  marker: '# notes: (2.6)'
  note: Skew symmetry (u^x)^T = -u^x.
- item: (2.7)
  status: erratum
  chapter: vectors
  marker: '# notes: (2.7) -- as printed'
  note: 'e^T b printed for e^T v (a slip or a misreading: cannot tell).'
- item: (2.8)
  status: verified
  chapter: vectors
  marker: '# notes: definition 2.2, (2.8)'
  note: Generalized cross product u^T e x e^T = e^T u^x.
- item: (2.9)
  status: erratum
  chapter: vectors
  marker: '# notes: (2.9) -- the middle term as printed'
  note: Result verified for rotations; the middle term lacks its ^x (extraction loss).
- item: (2.10)
  status: verified
  chapter: vectors
  marker: '# notes: (2.10)'
  note: 'Holds for every direction cosine matrix, which is what C is throughout the section: a hypothesis
    left implicit, not an error. For an orthogonal C, (Cu)^x = det(C) C u^x C^T; for any invertible C,
    (Cu)^x = det(C) C^{-T} u^x C^{-1}.'
- item: (2.11)
  status: verified
  chapter: vectors
  marker: '# notes: theorem 2.2, (2.11)'
  note: (u.v)u = e^T u u^T v = v^T u u^T e.
- item: (2.12)
  status: erratum
  chapter: dcm
  marker: '# notes: (2.12)'
  note: 'Transposes missing: u = e_b^T u_b = e_a^T u_a (notes or extraction: cannot tell).'
- item: (2.13)
  status: erratum
  chapter: dcm
  marker: '# notes: (2.13) -- as printed, two rows'
  note: Definition of C_ba; the printed matrix of dot products lacks its k_b row (extraction loss), and
    C_ba = e_b e_a lacks dot and transpose.
- item: (2.14)
  status: verified
  chapter: dcm
  marker: '# notes: (2.14), (2.15)'
  note: Three norm constraints; their proof lists only two rows (same loss as (2.13)).
- item: (2.15)
  status: verified
  chapter: dcm
  marker: '# notes: (2.14), (2.15)'
  note: Three orthogonality constraints.
- item: (2.16)
  status: verified
  chapter: dcm
  marker: '# notes: (2.16)'
  note: C^{-1} = C^T, via adj(C) C C^T = det(C) C^T.
- item: (2.17)
  status: verified
  chapter: dcm
  marker: '# notes: (2.17)'
  note: C_ab = C_ba^T = C_ba^{-1}.
- item: (2.18)
  status: erratum
  chapter: dcm
  marker: '# notes: (2.18)'
  note: 'det(C C) printed for det(C C^T) (a lost T or a slip: cannot tell).'
- item: (2.19)
  status: erratum
  chapter: dcm
  marker: '# notes: (2.19) -- the premise as printed'
  note: det = +1 is right for right-handed frames, but the printed premise C = adj(C) is false; the six
    constraints allow det = -1.
- item: (2.20)
  status: verified
  chapter: dcm
  marker: '# notes: (2.20)'
  note: C_ca = C_cb C_ba, as printed; its derivation writes e_b . e_a without transposes (the notation
    slip of (2.12)).
- item: (2.21)
  status: erratum
  chapter: euler_angles
  marker: '# notes: (2.21), as printed in the notes'
  note: C_y(theta) has sin(theta) for cos(theta) at (3,3); C_x, C_z right.
- item: (2.22)
  status: erratum
  chapter: euler_angles
  marker: '# notes: (2.22)'
  note: ZXZ matrix; cos(varpi) for cos(phi) at (1,2), a misreading of the extraction.
- item: (2.23)
  status: erratum
  chapter: euler_angles
  marker: '# notes: (2.23)'
  note: 'ZXZ angles: signs and indices right, but arctan of a ratio loses the quadrant; theta = 180 deg
    is singular too.'
- item: (2.24)
  status: erratum
  chapter: euler_angles
  marker: '# notes: (2.24)'
  note: ZXY matrix; C_31 has cos(phi) for cos(psi).
- item: (2.25)
  status: erratum
  chapter: euler_angles
  marker: '# notes: (2.25)'
  note: 'ZXY angles: theta and phi swapped, a sign lost; the singularity is at phi = +-90 deg.'
- item: (2.26)
  status: erratum
  chapter: axis_angle
  marker: '# notes: (2.26)'
  note: v printed for u; the text before it misdefines v and b_perp and writes a_par = b_par = e.
- item: (2.27)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.27), (2.28)'
  note: b = a(cos theta e + sin theta b_perp), read with unit directions.
- item: (2.28)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.27), (2.28)'
  note: Rodrigues formula, as printed.
- item: (2.29)
  status: erratum
  chapter: axis_angle
  marker: '# notes: (2.29) -- the text before it'
  note: (2.29) right; the text before it prints e x a = e_a^T e^T a, the ^x lost in extraction.
- item: (2.30)
  status: erratum
  chapter: axis_angle
  marker: '# notes: (2.30)'
  note: A stray e_a^T in the last term makes the sum ill-formed.
- item: (2.31)
  status: verified
  chapter: axis_angle
  marker: '# notes: theorem 2.3, (2.31), (2.32)'
  note: b = R_ba a.
- item: (2.32)
  status: verified
  chapter: axis_angle
  marker: '# notes: theorem 2.3, (2.31), (2.32)'
  note: R_ba = cos(Phi) E_3 + (1 - cos(Phi)) e e^T + sin(Phi) e^x.
- item: (2.33)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.33)'
  note: Entries of R_ba.
- item: (2.34)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.34), (2.35)'
  note: C_ba = R_ba^T, all three lines.
- item: (2.35)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.34), (2.35)'
  note: Entries of C_ba.
- item: (2.36)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.36)'
  note: cos(Phi) = (tr C - 1)/2; arccos alone is ill-conditioned near 0 and pi (numerical note).
- item: (2.37)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.37)'
  note: Axis from the skew part, sign right for the passive C_ba.
- item: (2.38)
  status: erratum
  chapter: axis_angle
  marker: '# notes: (2.38) -- the text before it'
  note: (2.38) right; the text before it prints C_ba = 2ee E_3 for 2ee^T - E_3 (extraction loss).
- item: (2.39)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.39)'
  note: 2 cos(Phi) = sum of the cosines of the like-axis angles - 1.
- item: (2.40)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.40)'
  note: Half-angle form.
- item: (2.41)
  status: verified
  chapter: axis_angle
  marker: '# notes: (2.41)'
  note: Small-angle approximation; relative error -(1 - sum e_k^4) Phi^2 / 48.
- item: (2.42)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.5, (2.42), (2.43)'
  note: q = a + bi + cj + dk.
- item: (2.43)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.5, (2.42), (2.43)'
  note: i^2 = j^2 = k^2 = ijk = -1; ijk = -1 recovered from the derived table.
- item: (2.44)
  status: definition
  chapter: quaternions
  marker: '# notes: (2.44), (2.48), (2.49)'
  note: Quaternion as a column [a, b, c, d]^T.
- item: (2.45)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.6, (2.45), (2.46), (2.47)'
  note: Scalar-vector pair [s, v].
- item: (2.46)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.6, (2.45), (2.46), (2.47)'
  note: Norm.
- item: (2.47)
  status: verified
  chapter: quaternions
  marker: '# notes: definition 2.6, (2.45), (2.46), (2.47)'
  note: Norm of the pair.
- item: (2.48)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.44), (2.48), (2.49)'
  note: Sum and difference in components.
- item: (2.49)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.44), (2.48), (2.49)'
  note: Sum and difference of pairs.
- item: (2.50)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.50)'
  note: Scalar multiplication, commutative.
- item: (2.51)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.51), (2.58) -- the term ak'
  note: ak printed for ahk (cannot tell whether the notes or the extraction dropped the h).
- item: (2.52)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.52)'
  note: jk = i right; the middle step ijk = -i lacks the left factor i (cannot tell whose).
- item: (2.53)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.53)'
  note: ij = k.
- item: (2.54)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.54)'
  note: ji = -k.
- item: (2.55)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.55), table 2.2 -- ki = j, the step missing where (2.55) would be'
  note: 'Lost in the text extraction, with its line: the derivations jump from (2.54) to (2.56). The lost
    step is ki = j, which table 2.2 uses; the chapter derives it.'
- item: (2.56)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.56)'
  note: ik = -j.
- item: (2.57)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.57)'
  note: kj = -i.
- item: (2.58)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.58)'
  note: Wrong signs in the i, j, k components; its first line repeats the ak of (2.51).
- item: (2.59)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.59)'
  note: Left-multiplication matrix L(q1).
- item: (2.60)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.60)'
  note: 'Right-multiplication matrix: entry (2,4) is c, should be -c.'
- item: (2.61)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.61)'
  note: Product as dot and cross products.
- item: (2.62)
  status: verified
  chapter: quaternions
  marker: '# notes: theorem 2.5, (2.62)'
  note: Grassmann product.
- item: (2.63)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.7, (2.63), theorem 2.6, (2.68)'
  note: 'Inverse: q q^{-1} = q^{-1} q = 1; both sides checked.'
- item: (2.64)
  status: erratum
  chapter: quaternions
  marker: '# notes: definition 2.8, (2.64), (2.65)'
  note: 'Conjugate printed a - bi - ci - dk: ci for cj.'
- item: (2.65)
  status: verified
  chapter: quaternions
  marker: '# notes: definition 2.8, (2.64), (2.65)'
  note: q^* = [s, -v]; the extracted text shows nu for v (extraction artefact).
- item: (2.66)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.66)'
  note: Middle line s^2 - v.v should be s^2 + v.v; the result is right.
- item: (2.67)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.67)'
  note: q^* q = q q^* = ||q||^2.
- item: (2.68)
  status: erratum
  chapter: quaternions
  marker: '# notes: (2.68) -- the chain before it'
  note: q^{-1} = q^*/||q||^2 right; the chain before it is garbled (q^* q q^{-1} = 1).
- item: (2.69)
  status: verified
  chapter: quaternions
  marker: '# notes: (2.69)'
  note: Inverse of a unit quaternion.
- item: (2.70)
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.9, (2.70), (2.71)'
  note: Pure quaternion [0, v].
- item: (2.71)
  status: verified
  chapter: quaternions
  marker: '# notes: definition 2.9, (2.70), (2.71)'
  note: Product of two pure quaternions.
- item: (2.72)
  status: erratum
  chapter: quaternion_rotation
  marker: '# notes: (2.72) -- a_par = b_par = e in the text before it'
  note: (2.72) right; the text before it writes a_par = b_par = e (cannot tell whose) and a_perp x e for
    e x a_perp (the notes').
- item: (2.73)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.72), (2.73), (2.74)'
  note: b_perp = (cos Phi + sin Phi e) a_perp.
- item: (2.74)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.72), (2.73), (2.74)'
  note: q = [cos Phi, sin Phi e].
- item: (2.75)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.75)'
  note: Components of q.
- item: (2.76)
  status: erratum
  chapter: quaternion_rotation
  marker: '# notes: (2.76)'
  note: '|q| = 1 is written with a vector u that should be the axis e: u in every line and in the remark
    before them, so read as the notes'' slip.'
- item: (2.77)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.77)'
  note: b = a_par + q a_perp (one-sided, full angle).
- item: (2.78)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: theorem 2.7, (2.78)'
  note: Half-angle quaternion.
- item: (2.79)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.79)'
  note: b = q q^* a_par + q q a_perp.
- item: (2.80)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: theorem 2.7, (2.80)'
  note: q a q^* is the Rodrigues formula.
- item: (2.81)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.81), (2.82)'
  note: Phi = 2 arccos q_0; printed twice in the extracted text; right for 0 < Phi < 2 pi but inaccurate
    near 0 (numerical note).
- item: (2.82)
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: (2.81), (2.82)'
  note: e = q / sin(arccos q_0); undefined at Phi = 0.
- item: (2.83)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.83)'
  note: L(q) and R(q).
- item: (2.84)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.84)'
  note: Matrices right; the right-hand sides = [L(q)], [R(q)] lost their ^T (extraction loss).
- item: (2.85)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.85) -- the parameter list before it'
  note: (2.85) right; the parameter list before it has q_2 = e_y cos(Phi/2) for sin.
- item: (2.86)
  status: verified
  chapter: euler_parameters
  marker: '# notes: theorem 2.8, (2.86)'
  note: R_ba(q).
- item: (2.87)
  status: verified
  chapter: euler_parameters
  marker: '# notes: theorem 2.9, (2.87)'
  note: C_ba(q) = R_ba(q)^T.
- item: (2.88)
  status: verified
  chapter: euler_parameters
  marker: '# notes: theorem 2.9, (2.88)'
  note: e_b = q^* e_a q read as components.
- item: (2.89)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.89), (2.90)'
  note: e e printed for e e^T (extraction loss).
- item: (2.90)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.89), (2.90)'
  note: Same lost ^T in its first three lines; the chain is right with them.
- item: (2.91)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.91)'
  note: C_ba named entrywise, repeats (2.87).
- item: (2.92)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.92), (2.93), (2.94), (2.95)'
  note: q from C, q_0 pivot.
- item: (2.93)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.92), (2.93), (2.94), (2.95)'
  note: q from C, q_1 pivot.
- item: (2.94)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.92), (2.93), (2.94), (2.95)'
  note: q from C, q_2 pivot.
- item: (2.95)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.92), (2.93), (2.94), (2.95)'
  note: q from C, q_3 pivot.
- item: (2.96)
  status: verified
  chapter: euler_parameters
  marker: '# notes: (2.96)'
  note: The four pivots; signs are not independent (a reading, not an error).
- item: (2.97)
  status: verified
  chapter: euler_parameters
  marker: '# notes: lemma 2.1, (2.97)'
  note: q_1^* q_2^* = (q_2 q_1)^*.
- item: (2.98)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.98) -- the reading q_ca = q_cb q_ba for frames, after it'
  note: Right for rotating vectors; read for frames, q_ca = q_ba q_cb, not q_cb q_ba.
- item: (2.99)
  status: erratum
  chapter: euler_parameters
  marker: '# notes: (2.99)'
  note: q_3^* printed for (q_dc)^*.
- item: (2.100)
  status: verified
  chapter: transforms
  marker: '# notes: (2.100)'
  note: a' = R a + t; not linear.
- item: (2.101)
  status: verified
  chapter: transforms
  marker: '# notes: (2.101)'
  note: a_1 = R_12 a_2 + t_12; t_21 = -R_12^T t_12, not -t_12.
- item: (2.102)
  status: erratum
  chapter: transforms
  marker: '# notes: (2.102) -- the reconstructed form'
  note: Lost in the text extraction; reconstructed T = [[R, t], [0^T, 1]] and checked.
- item: (2.103)
  status: erratum
  chapter: transforms
  marker: '# notes: (2.103)'
  note: T_1 T_1 printed for T_2 T_1.
- item: (2.104)
  status: verified
  chapter: transforms
  marker: '# notes: (2.104)'
  note: Inverse of T.
- item: (2.105)
  status: verified
  chapter: transforms
  marker: '# notes: (2.105)'
  note: Similarity T_S = [[sR, t], [0^T, 1]].
- item: (2.106)
  status: erratum
  chapter: transforms
  marker: '# notes: (2.106) -- an orthographic projection'
  note: T_A right; the text calls an affine transform an orthographic projection, which is singular.
- item: (2.107)
  status: erratum
  chapter: transforms
  marker: '# notes: (2.107) -- A singular, T_P invertible'
  note: T_P right; the text requires A invertible (T_P must be) and calls a^T a scaling (it is the perspective
    part).
- item: (3.1)
  status: verified
  chapter: proofs
  marker: '# notes: (3.1)'
  note: b = a_par + q a_perp with the full-angle q.
- item: (3.2)
  status: verified
  chapter: proofs
  marker: '# notes: (3.2), (3.6)'
  note: b = p p^{-1} a_par + p p a_perp.
- item: (3.3)
  status: verified
  chapter: proofs
  marker: '# notes: (3.3), (3.4), (3.5)'
  note: b = p a_par p^* + p a_perp p^*.
- item: (3.4)
  status: verified
  chapter: proofs
  marker: '# notes: (3.3), (3.4), (3.5)'
  note: b = p (a_par + a_perp) p^*.
- item: (3.5)
  status: verified
  chapter: proofs
  marker: '# notes: (3.3), (3.4), (3.5)'
  note: b = p a p^*.
- item: (3.6)
  status: definition
  chapter: proofs
  marker: '# notes: (3.2), (3.6)'
  note: Half-angle quaternion p.
- item: (3.7)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.7)'
  note: q a q^* is the Rodrigues formula; the expansion drops a term (line 7, the notes'), loses a sin
    in extraction (line 10), and writes b = twice (cannot tell whose).
- item: (3.8)
  status: verified
  chapter: proofs
  marker: '# notes: lemma 3.4, (3.8), (3.9)'
  note: (a x b) x c.
- item: (3.9)
  status: verified
  chapter: proofs
  marker: '# notes: lemma 3.4, (3.8), (3.9)'
  note: a x (b x c).
- item: (3.10)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.10)'
  note: Flawed argument (u used as a diagonal array; wrong basis in the display of b).
- item: (3.11)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.11)'
  note: False as printed; corrected C_ba = R_ba^T.
- item: (3.12)
  status: definition
  chapter: proofs
  marker: '# notes: (3.12), (3.13)'
  note: Unit axis e^T e = 1.
- item: (3.13)
  status: verified
  chapter: proofs
  marker: '# notes: (3.12), (3.13)'
  note: e^x e = 0.
- item: (3.14)
  status: verified
  chapter: proofs
  marker: '# notes: (3.14)'
  note: edot^x e = -e^x edot; the heading of item 3 reads as item 2's (cannot tell whose).
- item: (3.15)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.15)'
  note: Product right; the displays of edot^x and e^x are misprinted and the letter e is lost in some
    entries.
- item: (3.16)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.16)'
  note: edot^T e = 0 right; the reason given (derivative orthogonal to any vector) is false in general.
- item: (3.17)
  status: erratum
  chapter: proofs
  marker: '# notes: (3.17)'
  note: Printed = edot e^T; the displayed matrix is e edot^T.
- item: definition 1.1
  status: definition
  chapter: slam_problem
  marker: '# notes: definition 1.1, (1.1)'
  note: Motion equation (运动方程).
- item: definition 1.2
  status: definition
  chapter: slam_problem
  marker: '# notes: definition 1.2, (1.2)'
  note: Observation equation (观测方程).
- item: definition 1.3
  status: definition
  chapter: slam_problem
  marker: '# notes: definition 1.3, (1.8)'
  note: SLAM equations (SLAM 基本方程).
- item: definition 2.1
  status: definition
  chapter: vectors
  marker: '# notes: definition 2.1, (2.5)'
  note: Cross-product matrix (向量叉乘矩阵).
- item: definition 2.2
  status: definition
  chapter: vectors
  marker: '# notes: definition 2.2, (2.8)'
  note: Generalized cross product (广义向量叉乘运算).
- item: definition 2.3
  status: erratum
  chapter: euler_angles
  marker: '# notes: definition 2.3'
  note: 'Elementary rotation matrices (基元旋转矩阵): orthogonal, det +1, C(a)^-1 = C(-a); the definition prints
    the matrices of (2.21), with the wrong C_y.'
  see: (2.21)
- item: definition 2.4
  status: definition
  chapter: axis_angle
  marker: '# notes: definition 2.4'
  note: Euler axis/angle (欧拉轴/角); the text says S_a relative to S_a for S_b relative to S_a (cannot tell
    whose), and 方向余项矩阵 for 方向余弦矩阵 (an input-method near-homophone).
- item: definition 2.5
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.5, (2.42), (2.43)'
  note: Quaternion (四元数).
- item: definition 2.6
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.6, (2.45), (2.46), (2.47)'
  note: Norm of a quaternion (四元数的模长).
- item: definition 2.7
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.7, (2.63), theorem 2.6, (2.68)'
  note: Inverse (四元数的逆).
- item: definition 2.8
  status: erratum
  chapter: quaternions
  marker: '# notes: definition 2.8, (2.64), (2.65)'
  note: Conjugate (共轭四元数); the definition prints (2.64), with ci for cj.
  see: (2.64)
- item: definition 2.9
  status: definition
  chapter: quaternions
  marker: '# notes: definition 2.9, (2.70), (2.71)'
  note: Pure quaternion (纯四元数).
- item: theorem 2.1
  status: erratum
  chapter: vectors
  marker: '# notes: theorem 2.1, (2.9)'
  note: Cross-product matrix under a change of frame; the step before it prints a^x for u_a^x (extraction
    loss).
- item: theorem 2.2
  status: verified
  chapter: vectors
  marker: '# notes: theorem 2.2, (2.11)'
  note: Matrix form of (u.v)u.
- item: theorem 2.3
  status: verified
  chapter: axis_angle
  marker: '# notes: theorem 2.3, (2.31), (2.32)'
  note: Vector rotation matrix of the axis/angle.
- item: theorem 2.4
  status: verified
  chapter: axis_angle
  marker: '# notes: theorem 2.4'
  note: Direction cosine matrix of the axis/angle, C_ba = R_ba^T.
- item: theorem 2.5
  status: verified
  chapter: quaternions
  marker: '# notes: theorem 2.5, (2.62)'
  note: Grassmann product.
- item: theorem 2.6
  status: verified
  chapter: quaternions
  marker: '# notes: definition 2.7, (2.63), theorem 2.6, (2.68)'
  note: q^{-1} = q^*/||q||^2.
- item: theorem 2.7
  status: verified
  chapter: quaternion_rotation
  marker: '# notes: theorem 2.7, (2.78)'
  note: b = q a q^*.
- item: theorem 2.8
  status: verified
  chapter: euler_parameters
  marker: '# notes: theorem 2.8, (2.86)'
  note: Vector rotation matrix of the Euler parameters.
- item: theorem 2.9
  status: verified
  chapter: euler_parameters
  marker: '# notes: theorem 2.9, (2.87)'
  note: Direction cosine matrix of the Euler parameters.
- item: lemma 2.1
  status: verified
  chapter: euler_parameters
  marker: '# notes: lemma 2.1, (2.97)'
  note: Conjugate of a product; every printed line of the proof checked.
- item: lemma 3.1
  status: erratum
  chapter: proofs
  marker: '# notes: lemma 3.1'
  note: q^2 doubles the angle; a printed for the axis e three times.
- item: lemma 3.2
  status: erratum
  chapter: proofs
  marker: '# notes: lemma 3.2'
  note: q a_par = a_par q; a stray +alpha in the proof (cannot tell whose).
- item: lemma 3.3
  status: erratum
  chapter: proofs
  marker: '# notes: lemma 3.3'
  note: q a_perp = a_perp q^*; statement has a_par, three slips in the proof.
- item: lemma 3.4
  status: verified
  chapter: proofs
  marker: '# notes: lemma 3.4, (3.8), (3.9)'
  note: Vector triple product; proof omitted in the notes, given here.
- item: table 2.1
  status: verified
  chapter: vectors
  marker: '# notes: table 2.1'
  note: Cross products of the basis vectors, derived from the geometric definition.
- item: table 2.2
  status: verified
  chapter: quaternions
  marker: '# notes: table 2.2'
  note: Products of the quaternion units.
- item: table 2.3
  status: erratum
  chapter: transforms
  marker: '# notes: table 2.3'
  note: Degrees of freedom right; invariants misplaced and incomplete when read by inclusion.
- item: figure 1.1
  status: figure
  chapter: slam_problem
  marker: '# notes: figure 1.1'
  note: The classic visual SLAM pipeline, redrawn.
- item: figure 1.2
  status: figure
  chapter: slam_problem
  marker: '# notes: figure 1.2, (1.8)'
  note: The SLAM problem as a graph of poses and landmarks.
- item: figure 2.1
  status: figure
  chapter: euler_angles
  marker: '# notes: figure 2.1, figure 2.2, figure 2.3'
  note: Rotation about x (one panel of three).
- item: figure 2.2
  status: figure
  chapter: euler_angles
  marker: '# notes: figure 2.1, figure 2.2, figure 2.3'
  note: Rotation about y.
- item: figure 2.3
  status: figure
  chapter: euler_angles
  marker: '# notes: figure 2.1, figure 2.2, figure 2.3'
  note: Rotation about z.
- item: figure 2.4
  status: figure
  chapter: euler_angles
  marker: '# notes: figure 2.4'
  note: ZXZ sequence step by step.
- item: figure 2.5
  status: figure
  chapter: euler_angles
  marker: '# notes: figure 2.5'
  note: ZXY sequence step by step.
- item: figure 2.6
  status: figure
  chapter: axis_angle
  marker: '# notes: figure 2.6'
  note: Parallel and perpendicular parts of a rotated vector.
- item: figure 2.7
  status: figure
  chapter: axis_angle
  marker: '# notes: figure 2.7'
  note: The plane normal to the axis.
- item: figure 2.8
  status: figure
  chapter: axis_angle
  marker: '# notes: figure 2.8'
  note: Two frames related by an axis/angle.
- item: figure 2.9
  status: figure
  chapter: axis_angle
  marker: '# notes: figure 2.9'
  note: Angles between like axes.
- item: figure 2.10
  status: figure
  chapter: quaternion_rotation
  marker: '# notes: figure 2.10'
  note: Decomposition of a vector about the axis.
- item: figure 2.11
  status: figure
  chapter: quaternion_rotation
  marker: '# notes: figure 2.11'
  note: Half-angle products seen along the axis.
# The book's own results, beyond the notes: item is the label of the displayed equation;
# marker is the first line, '# book: (<label>, ...)', of the code cell(s) that check it.
book:
- item: ao-cost
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-cost, ao-translation)'
  references: [horn1987, umeyama1991]
  note: "The weighted least-squares cost of absolute orientation, expanded symbolically for three pairs."
- item: ao-translation
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-cost, ao-translation)'
  references: [horn1987, umeyama1991]
  note: "The optimal translation b_bar - s R a_bar from the gradient in t; the Hessian is 2 W E_3."
- item: ao-centred
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-centred, ao-cross-covariance)'
  references: [horn1987, umeyama1991]
  note: "The centred cost sigma_b - 2 s tr(R M) + s^2 sigma_a for an orthogonal R."
- item: ao-cross-covariance
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-centred, ao-cross-covariance)'
  references: [horn1987]
  note: "The cross-covariance matrix M and sum w b'^T R a' = tr(R M)."
- item: ao-dot-split
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-dot-split)'
  references: [horn1987]
  note: "b . (q a q*) = q^T R(a)^T L(b) q with the product matrices of notes (2.59)-(2.60), for every q."
- item: ao-horn-blocks
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-horn-blocks)'
  references: [horn1987]
  note: "Horn's symmetric traceless 4x4 matrix N(M), derived from the product matrices and checked against the paper."
- item: ao-rayleigh
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-rayleigh)'
  references: [horn1987]
  note: "tr(R(q) M) is the Rayleigh quotient of N(M): the best rotation is the top eigenvector."
- item: ao-scale
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-scale)'
  references: [horn1987, umeyama1991]
  note: "The scale lambda_1 / sigma_a and the minimised costs with and without scale."
- item: ao-svd
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-svd)'
  references: [kabsch1976, umeyama1991]
  note: "The SVD form with the reflection correction; N of a diagonal M gives lambda_1 = d1 + d2 + det(U V^T) d3."
- item: ao-collinear-eigen
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-collinear-eigen)'
  references: [horn1987]
  note: "Collinear points: N(u m^T) has double eigenvalues; a turn about the line leaves the cost unchanged."
- item: ao-gap-threshold
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-gap-threshold)'
  references: [horn1987]
  note: "The refusal threshold 2^-26 on the relative eigenvalue gap, measured on degenerate and general data."
- item: ao-charpoly
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-charpoly)'
  references: [horn1987]
  note: "The characteristic polynomial of N: no cubic term, c2 = -2 |M|_F^2, c1 = -8 det M, c0 = det N (Laplace's expansion)."
- item: ao-adjugate
  status: derived
  chapter: absolute_orientation
  marker: '# book: (ao-adjugate)'
  references: [horn1987]
  note: "The eigenvector as a column of adj(N - lambda_1 E), whose trace -p'(lambda_1) bounds the eigenvalue gap from below."
- item: so3-hat
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-hat)'
  references: [barfoot2017, sola2018]
  note: "The hat map of so(3) is the cross-product matrix; its commutator is the cross product."
- item: so3-cube
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-cube)'
  references: [barfoot2017]
  note: "(phi^)^3 = -theta^2 phi^ and the resulting rule for every power, checked for n = 1..10."
- item: so3-exp-series
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-exp-series, so3-exp)'
  references: [barfoot2017, sola2018]
  note: "The matrix exponential's series split into two scalar series by the power rule."
- item: so3-exp
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-exp-series, so3-exp)'
  references: [barfoot2017, sola2018]
  note: "The two series summed by sympy: the exponential map is the Rodrigues form of rotation_matrix_from_rotvec."
- item: so3-log
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-log)'
  references: [barfoot2017, sola2018]
  note: "rotvec_from_rotation_matrix is the logarithm on angles in [0, pi]: exp(log R) = R checked at the hard angles."
- item: so3-jl-def
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jl-def)'
  references: [barfoot2017, sola2018]
  note: "The defining first-order properties of the left and right Jacobians, checked by central differences."
- item: so3-jl
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jl)'
  references: [barfoot2017]
  note: "J_l as the integral of exp(s phi^) and as sum (phi^)^n/(n+1)!, coefficients (1 - cos)/theta^2 and (theta - sin)/theta^3."
- item: so3-jr
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jr)'
  references: [barfoot2017, sola2018]
  note: "J_r(phi) = J_l(-phi) = J_l^T and J_l = exp(phi^) J_r."
- item: so3-jl-inv
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jl-inv, so3-jr-inv)'
  references: [barfoot2017]
  note: "The inverse of J_l solved for in the span of E_3, phi^, (phi^)^2: -1/2 and (1 - (theta/2) cot(theta/2))/theta^2."
- item: so3-jr-inv
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jl-inv, so3-jr-inv)'
  references: [barfoot2017]
  note: "The inverse of the right Jacobian, the transpose of the left one's inverse."
- item: so3-jl-axis
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-jl-axis)'
  references: [barfoot2017]
  note: "J_l and its inverse in the unit axis, the careful path beyond the kernels' guard."
- item: so3-adjoint
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-adjoint)'
  references: [barfoot2017, sola2018]
  note: "(R a)^ = R a^ R^T for R of a unit quaternion, so Ad_R = R; R exp(phi^) R^T = exp((R phi)^)."
- item: so3-dpoint
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-dpoint)'
  references: [barfoot2017, sola2018]
  note: "The derivative of a rotated point under a left (-(R p)^) and a right (-R p^) perturbation."
- item: so3-bch
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-bch)'
  references: [barfoot2017, sola2018]
  note: "First-order BCH with the inverse Jacobians; its error shown to be of second order (slope 2.0)."
- item: so3-coef-a
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-coef-a, so3-coef-c)'
  references: [barfoot2017]
  note: "The half-angle form of the coefficient a, and its series below a switch derived from the error models."
- item: so3-coef-c
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-coef-a, so3-coef-c)'
  references: [barfoot2017]
  note: "The coefficients b and c, their series and switch points derived from the error models."
- item: so3-guard
  status: derived
  chapter: lie_so3
  marker: '# book: (so3-guard)'
  references: [barfoot2017]
  note: "The kernels' guard phi.phi <= SQUARES_MAX; their steps substituted back are the derived matrices."
- item: se3-hat
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-hat)'
  references: [barfoot2017, sola2018]
  note: "The twist [rho, phi] (translation first), its 4x4 hat and vee, inverse to each other."
- item: se3-cube
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-cube, se3-powers)'
  references: [barfoot2017]
  note: "(phi^)^3 = -theta^2 phi^, and the odd and even powers it gives."
- item: se3-powers
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-cube, se3-powers)'
  references: [barfoot2017]
  note: "The block form of the powers of a twist matrix, by induction."
- item: se3-exp
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-exp, se3-v)'
  references: [barfoot2017, sola2018]
  note: "exp(xi^) = [[R, V rho], [0, 1]] from the series of the matrix exponential summed by sympy; R is Rodrigues."
- item: se3-v
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-exp, se3-v)'
  references: [barfoot2017]
  note: "The V matrix, sum (phi^)^n / (n+1)!, in closed form; it is the SO(3) left Jacobian."
- item: se3-vinv
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-vinv)'
  references: [barfoot2017, sola2018]
  note: "V^-1 = I - phi^/2 + (1 - (theta/2) cot(theta/2))/theta^2 (phi^)^2 solved from V W = I; the log of a pose."
- item: se3-adjoint
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-adjoint)'
  references: [barfoot2017, sola2018]
  note: "Ad_T = [[R, t^ R], [0, R]] from T xi^ T^-1 = (Ad_T xi)^, with R of a unit quaternion."
- item: se3-ad
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-ad)'
  references: [barfoot2017]
  note: "The commutator of two twist matrices is the hat of ad(xi_1) xi_2, ad = [[phi^, rho^], [0, phi^]]."
- item: se3-jl
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-jl, se3-q)'
  references: [barfoot2017]
  note: "J_l = sum ad^n/(n+1)! = integral of Ad(exp(s xi^)) over [0, 1], by the ODE G' = ad G."
- item: se3-q
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-jl, se3-q)'
  references: [barfoot2017]
  note: "The blocks of J_l: J = V, and Q from the integral equal to Barfoot's published eq. 7.86."
- item: se3-jr
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-jr)'
  references: [barfoot2017, sola2018]
  note: "J_r(xi) = Ad(exp(-xi^)) J_l(xi) = J_l(-xi)."
- item: se3-point
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-point)'
  references: [barfoot2017, sola2018]
  note: "The derivative of a transformed point: [I, -(Tp)^] for a left and [R, -R p^] for a right perturbation."
- item: se3-screw
  status: derived
  chapter: lie_se3
  marker: '# book: (se3-screw)'
  references: [barfoot2017]
  note: "exp(s xi^) as a screw motion: the axis through phi x rho / theta^2 along phi slides by s h phi."
- item: ql-pure-square
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-pure-square)'
  references: [sola2017]
  note: "The square of a pure quaternion is real: [0, u]^2 = -|u|^2."
- item: ql-exp-pure
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-exp-pure)'
  references: [sola2017, sola2018]
  note: "exp([0, u]) = [cos|u|, sin|u| u/|u|], summed from the power series by sympy."
- item: ql-exp-rotvec
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-exp-rotvec)'
  references: [sola2017, sola2018]
  note: "quat_exp(v) = exp([0, v/2]); its rotation matrix is the Rodrigues matrix of v."
- item: ql-log
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-log)'
  references: [sola2017, sola2018]
  note: "quat_log(q) = 2 atan2(|q_v|, |w|) sign(w) q_v/|q_v|, angle in [0, pi], inverse of quat_exp."
- item: ql-slerp-def
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-slerp-def, ql-slerp-closed)'
  references: [shoemake1985]
  note: "slerp(q0, q1, t) = q0 exp(t log(q0* q1))."
- item: ql-slerp-closed
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-slerp-def, ql-slerp-closed)'
  references: [shoemake1985]
  note: "The closed form sin((1-t)Omega)/sin(Omega) q0 + sin(t Omega)/sin(Omega) q1 equals the definition."
- item: ql-slerp-angle
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-slerp-angle, ql-slerp-sinc)'
  references: [shoemake1985]
  note: "Omega = 2 atan2(|q0 - q1|, |q0 + q1|) for unit quaternions."
- item: ql-slerp-sinc
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-slerp-angle, ql-slerp-sinc)'
  references: [shoemake1985]
  note: "The slerp coefficients as t sinc(t Omega)/sinc(Omega), without 0/0 at Omega = 0."
- item: ql-kinematics
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-kinematics)'
  references: [sola2017]
  note: "Body-frame quaternion kinematics q_dot = 1/2 q [0, omega] = 1/2 R([0, omega]) q."
- item: ql-integrate-exact
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-integrate-exact)'
  references: [sola2017]
  note: "exp(1/2 R([0, omega]) dt) = R(quat_exp(omega dt)): q quat_exp(omega dt) is exact for a constant omega."
- item: ql-integrate-first-order
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-integrate-first-order, ql-first-order-error)'
  references: [sola2017]
  note: "The first-order step q [1, omega dt/2], normalised."
- item: ql-first-order-error
  status: derived
  chapter: quaternion_lie
  marker: '# book: (ql-integrate-first-order, ql-first-order-error)'
  references: [sola2017]
  note: "Its angle error per step is theta - 2 atan(theta/2) = theta^3/12 - theta^5/80 + O(theta^7)."
