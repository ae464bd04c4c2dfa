# Errata of the notes, chapters 1-3. `errata`: places where the notes as extracted are wrong,
# each shown by a code cell that runs (marker). `item` is the ledger item the place belongs to;
# `where` is the exact place. `source`: notes (the notes' own slip), extraction (damage done by
# the PDF text extraction) or cannot tell. `unchecked`: slips in the prose seen by the chapters,
# not checkable by computation.
errata:
- item: (1.2)
  chapter: slam_problem
  marker: '# notes: (1.2) -- the noise named v_{k,i} in the text that follows it'
  where: text after (1.2)
  printed: v_{k,i}
  corrected: v_{k,j}
  kind: wrong index
  source: cannot tell
  note: 'The index i appears nowhere else. i and j are one stroke apart, so a misread index cannot be
    excluded: cannot tell.'
- item: (1.7)
  chapter: slam_problem
  marker: '# notes: (1.7) -- the printed bearing fails, atan2 passes'
  where: (1.7), bearing
  printed: \phi_{k,j} = \arctan\left(\frac{y_{2,j} - x_{2,k}}{y_{1,j} - x_{1,k}}\right)
  corrected: \phi_{k,j} = \operatorname{atan2}\left(y_{2,j} - x_{2,k},\ y_{1,j} - x_{1,k}\right)
  kind: wrong formula
  source: notes
  note: Landmarks behind the robot come out 180 degrees off.
- item: (2.1)
  chapter: vectors
  marker: '# notes: (2.1) -- as printed, against (2.2)'
  where: (2.1)
  printed: \boldsymbol{u} = u_s \boldsymbol{i} + u_y \boldsymbol{j} + u_z \boldsymbol{k}
  corrected: \boldsymbol{u} = u_x \boldsymbol{i} + u_y \boldsymbol{j} + u_z \boldsymbol{k}
  kind: typo
  source: cannot tell
  note: 'A single letter differs (s for x). s sits next to x on a keyboard, which leans towards a typing
    slip, but a misreading of the extraction looks the same: cannot tell.'
- item: (2.7)
  chapter: vectors
  marker: '# notes: (2.7) -- as printed'
  where: (2.7), left-hand side
  printed: u^T\boldsymbol{e} \times \boldsymbol{e}^T b = \boldsymbol{e}^T u^\times v
  corrected: u^T\boldsymbol{e} \times \boldsymbol{e}^T v = \boldsymbol{e}^T u^\times v
  kind: typo
  source: cannot tell
  note: 'A single letter differs (b for v). b sits next to v on a keyboard, which leans towards a typing
    slip, but a misreading of the extraction looks the same: cannot tell.'
- item: theorem 2.1
  chapter: vectors
  marker: '# notes: theorem 2.1 -- the step before it, as printed'
  where: derivation before theorem 2.1
  printed: C_{ab} w_b = a^\times C_{ab} v_b
  corrected: C_{ab} w_b = u_a^\times C_{ab} v_b
  kind: extraction loss
  source: extraction
  note: The letter u of u_a dropped; the next expression carries it.
- item: (2.9)
  chapter: vectors
  marker: '# notes: (2.9) -- the middle term as printed'
  where: (2.9), middle term
  printed: u_b^\times = (C_{ba} u_a) = C_{ba} u_a^\times C_{ab}
  corrected: u_b^\times = (C_{ba} u_a)^\times = C_{ba} u_a^\times C_{ab}
  kind: extraction loss
  source: extraction
  note: The superscript x dropped.
- item: (2.12)
  chapter: dcm
  marker: '# notes: (2.12)'
  where: (2.12), the line after it, (2.13), derivation of (2.20)
  printed: \mathbf{u} = \mathbf{e}_b u_b = \mathbf{e}_a u_a
  corrected: \mathbf{u} = \mathbf{e}_b^T u_b = \mathbf{e}_a^T u_a
  kind: omission
  source: cannot tell
  note: 'Transposes (and dots) missing in four places; the extraction drops superscripts elsewhere (2.84),
    (2.89), but a consistent notation of the notes would look the same: cannot tell.'
- item: (2.13)
  chapter: dcm
  marker: '# notes: (2.13) -- as printed, two rows'
  where: (2.13), middle matrix
  printed: \begin{bmatrix} \mathbf{i}_b\cdot\mathbf{i}_a & \mathbf{i}_b\cdot\mathbf{j}_a & \mathbf{i}_b\cdot\mathbf{k}_a
    \\ \mathbf{j}_b\cdot\mathbf{i}_a & \mathbf{j}_b\cdot\mathbf{j}_a & \mathbf{j}_b\cdot\mathbf{k}_a \end{bmatrix}
  corrected: \begin{bmatrix} \mathbf{i}_b\cdot\mathbf{i}_a & \mathbf{i}_b\cdot\mathbf{j}_a & \mathbf{i}_b\cdot\mathbf{k}_a
    \\ \mathbf{j}_b\cdot\mathbf{i}_a & \mathbf{j}_b\cdot\mathbf{j}_a & \mathbf{j}_b\cdot\mathbf{k}_a \\
    \mathbf{k}_b\cdot\mathbf{i}_a & \mathbf{k}_b\cdot\mathbf{j}_a & \mathbf{k}_b\cdot\mathbf{k}_a \end{bmatrix}
  kind: extraction loss
  source: extraction
  note: The k_b row is lost (also in the proof of (2.14)).
- item: (2.18)
  chapter: dcm
  marker: '# notes: (2.18)'
  where: (2.18)
  printed: \det(C_{ba})\det(C_{ba}) = [\det(C_{ba})]^2 = \det(C_{ba}C_{ba}) = 1
  corrected: \det(C_{ba})\det(C_{ba}^T) = [\det(C_{ba})]^2 = \det(C_{ba}C_{ba}^T) = 1
  kind: omission
  source: cannot tell
  note: 'C C is not the identity; the argument needs C C^T. A lost superscript, as in (2.84) and (2.89),
    or a slip of the notes: cannot tell.'
- item: (2.19)
  chapter: dcm
  marker: '# notes: (2.19) -- the premise as printed'
  where: argument for (2.19)
  printed: C_{ba} = \operatorname{adj}(C_{ba}) \Rightarrow \det(C_{ba}) = +1
  corrected: \operatorname{adj}(C_{ba}) = \det(C_{ba})\, C_{ba}^T, \quad \det C_{ba} = (\mathbf{i}_b \times
    \mathbf{j}_b)\cdot\mathbf{k}_b = +1
  kind: flawed argument
  source: notes
  note: Premise false; the six constraints allow det = -1; +1 needs both frames right-handed.
- item: (2.21)
  chapter: euler_angles
  marker: '# notes: (2.21), as printed in the notes'
  where: (2.21), C_y entry (3,3)
  printed: C_y(\theta) = \begin{bmatrix} \cos\theta & 0 & -\sin\theta \\ 0 & 1 & 0 \\ \sin\theta & 0 &
    \sin\theta \end{bmatrix}
  corrected: C_y(\theta) = \begin{bmatrix} \cos\theta & 0 & -\sin\theta \\ 0 & 1 & 0 \\ \sin\theta & 0
    & \cos\theta \end{bmatrix}
  kind: typo
  source: notes
  note: 'The printed matrix is not orthogonal. A whole word (sin for cos), repeated in definition 2.3:
    an error of the notes.'
- item: (2.22)
  chapter: euler_angles
  marker: '# notes: (2.22)'
  where: (2.22), entry (1,2)
  printed: \cos\varpi\sin\psi + \sin\varphi\cos\theta\cos\psi
  corrected: \cos\varphi\sin\psi + \sin\varphi\cos\theta\cos\psi
  kind: extraction loss
  source: extraction
  note: varpi is a misreading of varphi.
- item: (2.23)
  chapter: euler_angles
  marker: '# notes: (2.23)'
  where: (2.23)
  printed: \psi = -\tan^{-1}\frac{C_{31}}{C_{32}},\quad \theta = \cos^{-1} C_{33},\quad \varphi = \tan^{-1}\frac{C_{13}}{C_{23}}
  corrected: \psi = \operatorname{atan2}(C_{31}, -C_{32}),\quad \theta = \cos^{-1} C_{33},\quad \varphi
    = \operatorname{atan2}(C_{13}, C_{23})
  kind: wrong formula
  source: notes
  note: Arctan of a ratio returns psi - pi and phi + pi for some frames.
- item: (2.23)
  chapter: euler_angles
  marker: '# notes: (2.23) -- the singular cases'
  where: sentence after (2.23)
  printed: \theta = 0^\circ \text{ singular}
  corrected: \theta = 0^\circ \text{ and } \theta = 180^\circ \text{ singular}
  kind: omission
  source: notes
  note: theta = 180 deg is a second singular value.
- item: (2.24)
  chapter: euler_angles
  marker: '# notes: (2.24)'
  where: (2.24), entry C_31
  printed: \sin\theta\cos\varphi + \sin\varphi\cos\theta\sin\psi
  corrected: \sin\theta\cos\psi + \sin\varphi\cos\theta\sin\psi
  kind: typo
  source: cannot tell
  note: 'phi for psi; the printed matrix is not orthogonal. The extraction misreads these Greek letters
    elsewhere (varpi in (2.22)): cannot tell.'
- item: (2.25)
  chapter: euler_angles
  marker: '# notes: (2.25)'
  where: (2.25)
  printed: \psi = -\tan^{-1}\frac{C_{21}}{C_{22}},\quad \theta = \sin^{-1} C_{23},\quad \varphi = \tan^{-1}\frac{C_{13}}{C_{33}}
  corrected: \psi = \operatorname{atan2}(-C_{21}, C_{22}),\quad \varphi = \sin^{-1} C_{23},\quad \theta
    = \operatorname{atan2}(-C_{13}, C_{33})
  kind: swapped symbols
  source: notes
  note: theta and phi swapped relative to (2.24).
- item: (2.25)
  chapter: euler_angles
  marker: '# notes: (2.25)'
  where: (2.25), last formula
  printed: \tan^{-1}\frac{C_{13}}{C_{33}}
  corrected: \tan^{-1}\frac{-C_{13}}{C_{33}}
  kind: sign
  source: cannot tell
  note: 'The ratio is -tan(theta); the minus sign is lost, by the notes or the extraction: cannot tell.'
- item: (2.25)
  chapter: euler_angles
  marker: '# notes: (2.25) -- the singularity'
  where: sentence after (2.25)
  printed: \theta = \pm 90^\circ \text{ singular}
  corrected: \varphi = \pm 90^\circ \text{ singular}
  kind: swapped symbols
  source: notes
  note: Follows the swapped names of (2.25).
- item: (2.26)
  chapter: axis_angle
  marker: '# notes: (2.26) -- a_par = b_par = e in the text before it'
  where: text before (2.26)
  printed: \mathbf{a}_\parallel = \mathbf{b}_\parallel = \mathbf{e}
  corrected: \mathbf{a}_\parallel = \mathbf{b}_\parallel = (\mathbf{e}\cdot\mathbf{a})\,\mathbf{e}
  kind: omission
  source: cannot tell
  note: 'A component written as its direction. The same words recur before (2.72), so the sentence is
    the notes'', but ''= e'' may be a misread ''parallel to e'': cannot tell.'
- item: (2.26)
  chapter: axis_angle
  marker: '# notes: (2.26) -- the unit vector v in the text before it'
  where: text before (2.26), definition of v
  printed: \mathbf{v} = \mathbf{a}_\perp = \frac{\mathbf{e}\times\mathbf{a}}{|\mathbf{e}\times\mathbf{a}|}
  corrected: \mathbf{u} = \frac{\mathbf{a}_\perp}{|\mathbf{a}_\perp|},\quad \mathbf{v} = \frac{\mathbf{e}\times\mathbf{a}}{|\mathbf{e}\times\mathbf{a}|}
    = \mathbf{e}\times\mathbf{u}
  kind: swapped symbols
  source: notes
  note: v is perpendicular to a_perp; the direction of a_perp is u.
- item: (2.26)
  chapter: axis_angle
  marker: '# notes: (2.26) -- b_perp in the text before it'
  where: text before (2.26), second form of b_perp
  printed: \mathbf{b}_\perp = \cos\Phi\,(\mathbf{a}_\perp\times\mathbf{e}) + \sin\Phi\,\mathbf{a}_\perp
  corrected: \mathbf{b}_\perp = \cos\Phi\,\mathbf{u} + \sin\Phi\,(\mathbf{e}\times\mathbf{u})
  kind: swapped symbols
  source: notes
  note: Holds only with the wrong v = a_perp; first form right.
- item: (2.26)
  chapter: axis_angle
  marker: '# notes: (2.26)'
  where: (2.26), second form
  printed: \mathbf{a} = a(\cos\theta\,\mathbf{e} + \sin\theta\,\mathbf{v})
  corrected: \mathbf{a} = a(\cos\theta\,\mathbf{e} + \sin\theta\,\mathbf{u})
  kind: swapped symbols
  source: notes
  note: v where u belongs, a consequence of v = a_perp.
- item: (2.29)
  chapter: axis_angle
  marker: '# notes: (2.29) -- the text before it'
  where: text before (2.29)
  printed: \mathbf{e}\times\mathbf{a} = \mathbf{e}_a^T\mathbf{e}^T\mathbf{a}
  corrected: \mathbf{e}\times\mathbf{a} = \mathbf{e}_a^T\mathbf{e}^\times\mathbf{a}
  kind: extraction loss
  source: extraction
  note: The superscript x read as T; (2.29) itself has it right.
- item: (2.30)
  chapter: axis_angle
  marker: '# notes: (2.30)'
  where: (2.30), last term
  printed: \mathbf{b} = \left[\cos\Phi\,E_3 + (1 - \cos\Phi)\,\mathbf{e}\mathbf{e}^T + \sin\Phi\,\mathbf{e}_a^T\mathbf{e}^\times\right]\mathbf{a}
  corrected: \mathbf{b} = \left[\cos\Phi\,E_3 + (1 - \cos\Phi)\,\mathbf{e}\mathbf{e}^T + \sin\Phi\,\mathbf{e}^\times\right]\mathbf{a}
  kind: typo
  source: notes
  note: A stray basis row e_a^T left over from (2.29); the sum is ill-formed.
- item: (2.38)
  chapter: axis_angle
  marker: '# notes: (2.38) -- the text before it'
  where: text before (2.38)
  printed: C_{ba} = 2\mathbf{e}\mathbf{e}\,E_3
  corrected: C_{ba} = 2\mathbf{e}\mathbf{e}^T - E_3
  kind: extraction loss
  source: extraction
  note: The ^T and the minus sign lost.
- item: (2.51)
  chapter: quaternions
  marker: '# notes: (2.51), (2.58) -- the term ak'
  where: (2.51), first line
  printed: ae + afi + agj + ak
  corrected: ae + afi + agj + ahk
  kind: typo
  source: cannot tell
  note: 'The h dropped; every other h survives. The same line recurs in (2.58), which leans towards a
    line copied by the notes, yet a misreading repeated on the same glyphs cannot be excluded: cannot
    tell.'
- item: (2.52)
  chapter: quaternions
  marker: '# notes: (2.52)'
  where: (2.52), middle step
  printed: ijk = -i
  corrected: i\,ijk = -i
  kind: typo
  source: cannot tell
  note: 'One i missing in front of ijk: a slip of the notes or a glyph lost in the extraction, cannot
    tell.'
- item: (2.55)
  chapter: quaternions
  marker: '# notes: (2.55), table 2.2 -- ki = j, the step missing where (2.55) would be'
  where: between (2.54) and (2.56)
  printed: \text{(missing from the extracted text)}
  corrected: ki = j
  kind: extraction loss
  source: extraction
  note: 'The line numbered (2.55) is lost, as (2.102) is: the derivations jump from (2.54) to (2.56),
    and automatically numbered equations do not skip a number. Table 2.2 uses ki = j, the product that
    line derives.'
- item: (2.58)
  chapter: quaternions
  marker: '# notes: (2.58)'
  where: (2.58), imaginary components
  printed: (be - af - dg - ch)i + (ce - df - ag - bh)j + (de - cf - bg - ah)k
  corrected: (be + af + ch - dg)i + (ce + ag + df - bh)j + (de + ah + bg - cf)k
  kind: sign
  source: notes
  note: Two of four terms have the wrong sign in each component.
- item: (2.58)
  chapter: quaternions
  marker: '# notes: (2.51), (2.58) -- the term ak'
  where: (2.58), first line
  printed: q_1 q_2 = ae + afi + agj + ak
  corrected: q_1 q_2 = ae + afi + agj + ahk
  kind: typo
  source: cannot tell
  note: 'The ak of (2.51) again; see there: cannot tell.'
- item: (2.60)
  chapter: quaternions
  marker: '# notes: (2.60)'
  where: (2.60), row 2, column 4
  printed: c
  corrected: -c
  kind: sign
  source: cannot tell
  note: 'kj comes out +i with the printed matrix. A lost minus sign, which the extraction also drops before
    (2.38): cannot tell.'
- item: (2.64)
  chapter: quaternions
  marker: '# notes: definition 2.8, (2.64), (2.65)'
  where: (2.64)
  printed: q^* = a - bi - ci - dk
  corrected: q^* = a - bi - cj - dk
  kind: typo
  source: cannot tell
  note: 'A single glyph differs (i for j); an extraction misreading and a slip of the notes look alike
    here: cannot tell.'
- item: (2.66)
  chapter: quaternions
  marker: '# notes: (2.66)'
  where: (2.66), middle line
  printed: '[s^2 - \mathbf{v}\cdot\mathbf{v},\ \ldots]'
  corrected: '[s^2 - \mathbf{v}\cdot(-\mathbf{v}),\ \ldots] = [s^2 + \mathbf{v}\cdot\mathbf{v},\ \ldots]'
  kind: sign
  source: cannot tell
  note: 'The next line is right. A lost sign or bracket: cannot tell.'
- item: (2.68)
  chapter: quaternions
  marker: '# notes: (2.68) -- the chain before it'
  where: chain before (2.68)
  printed: q q^{-1} = 1 \rightarrow q^* q q^{-1} = 1
  corrected: q q^{-1} = 1 \rightarrow q^* q q^{-1} = q^*
  kind: extraction loss
  source: extraction
  note: The arrow labels and a right-hand side garbled.
- item: (2.72)
  chapter: quaternion_rotation
  marker: '# notes: (2.72) -- a_par = b_par = e in the text before it'
  where: text before (2.72)
  printed: \mathbf{a}_\parallel = \mathbf{b}_\parallel = \mathbf{e}
  corrected: \mathbf{a}_\parallel = \mathbf{b}_\parallel = (\mathbf{e}\cdot\mathbf{a})\,\mathbf{e}
  kind: omission
  source: cannot tell
  note: 'As in the text before (2.26): the words are the notes'', ''= e'' may be a misread ''parallel
    to e'': cannot tell.'
- item: (2.72)
  chapter: quaternion_rotation
  marker: '# notes: (2.72) -- a_perp x e in the text before it'
  where: prose before (2.72)
  printed: \mathbf{a}_\perp\times\mathbf{e}
  corrected: \mathbf{e}\times\mathbf{a}_\perp
  kind: swapped symbols
  source: notes
  note: The factors of the cross product swapped (the sign flips); the extraction does not reorder factors,
    and the formula above the sentence has them right.
- item: (2.76)
  chapter: quaternion_rotation
  marker: '# notes: (2.76)'
  where: (2.76)
  printed: \lVert q\rVert = \sqrt{\cos^2\Phi + (\sin\Phi\,\mathbf{u}\cdot\sin\Phi\,\mathbf{u})} = 1
  corrected: \lVert q\rVert = \sqrt{\cos^2\Phi + (\sin\Phi\,\mathbf{e}\cdot\sin\Phi\,\mathbf{e})} = 1
  kind: typo
  source: notes
  note: 'A leftover name u for the axis e. The letter is u in all four lines and in the remark before
    them (||u|| = 1); a misreading would not be that consistent: read as the notes'' slip.'
- item: (2.84)
  chapter: euler_parameters
  marker: '# notes: (2.84)'
  where: (2.84), right-hand sides
  printed: L(q^*) = [L(q)],\quad R(q^*) = [R(q)]
  corrected: L(q^*) = [L(q)]^T,\quad R(q^*) = [R(q)]^T
  kind: extraction loss
  source: extraction
  note: The superscripts T lost; the matrices are right.
- item: (2.85)
  chapter: euler_parameters
  marker: '# notes: (2.85) -- the parameter list before it'
  where: parameter list before (2.85)
  printed: q_2 = e_y\cos\frac{\Phi}{2}
  corrected: q_2 = e_y\sin\frac{\Phi}{2}
  kind: typo
  source: notes
  note: With cos the norm is 1 + e_y^2 cos(Phi).
- item: (2.89)
  chapter: euler_parameters
  marker: '# notes: (2.89), (2.90)'
  where: (2.89)
  printed: (1 - \cos\Phi)\,\mathbf{e}\mathbf{e}
  corrected: (1 - \cos\Phi)\,\mathbf{e}\mathbf{e}^T
  kind: extraction loss
  source: extraction
  note: e e of two columns is undefined; (2.34) has e e^T.
- item: (2.90)
  chapter: euler_parameters
  marker: '# notes: (2.89), (2.90)'
  where: (2.90), first three lines
  printed: 2\sin^2\frac{\Phi}{2}\,\mathbf{e}\mathbf{e},\quad 2\left(\mathbf{e}\sin\frac{\Phi}{2}\right)\left(\mathbf{e}\sin\frac{\Phi}{2}\right)
  corrected: 2\sin^2\frac{\Phi}{2}\,\mathbf{e}\mathbf{e}^T,\quad 2\left(\mathbf{e}\sin\frac{\Phi}{2}\right)\left(\mathbf{e}\sin\frac{\Phi}{2}\right)^T
  kind: extraction loss
  source: extraction
  note: Same lost ^T.
- item: (2.98)
  chapter: euler_parameters
  marker: '# notes: (2.98) -- the reading q_ca = q_cb q_ba for frames, after it'
  where: text after (2.98) and the note on the order of rotations
  printed: q_{ca} = q_{cb}\,q_{ba} \text{ (frame } S_c \text{ relative to } S_a\text{)}
  corrected: q_{ca} = q_{ba}\,q_{cb} \text{ (frames; } q_{cb}\,q_{ba} \text{ composes vector rotations)}
  kind: flawed argument
  source: notes
  note: 'Error of the notes: a vector-rotation identity read as a frame composition.'
- item: (2.99)
  chapter: euler_parameters
  marker: '# notes: (2.99)'
  where: (2.99)
  printed: d = q_{dc}(q_{cb}q_{ba})\,a\,(q_{cb}q_{ba})^* q_3^*
  corrected: d = q_{dc}(q_{cb}q_{ba})\,a\,(q_{cb}q_{ba})^* (q_{dc})^*
  kind: wrong index
  source: notes
  note: A name of another scheme (q_3 for the third rotation), not a misread glyph.
- item: (2.102)
  chapter: transforms
  marker: '# notes: (2.102) -- the reconstructed form'
  where: (2.102)
  printed: \text{(missing from the extracted text)}
  corrected: \begin{bmatrix} a' \\ 1 \end{bmatrix} = \begin{bmatrix} R & t \\ 0^T & 1 \end{bmatrix} \begin{bmatrix}
    a \\ 1 \end{bmatrix} = T\tilde{a}
  kind: extraction loss
  source: extraction
  note: Reconstructed from the text after it and table 2.3.
- item: (2.103)
  chapter: transforms
  marker: '# notes: (2.103)'
  where: (2.103)
  printed: \tilde{c} = T_1 T_1 \tilde{a}
  corrected: \tilde{c} = T_2 T_1 \tilde{a}
  kind: wrong index
  source: cannot tell
  note: 'T_1 T_2 is wrong as well. One digit differs: cannot tell.'
- item: (2.106)
  chapter: transforms
  marker: '# notes: (2.106) -- an orthographic projection'
  where: §2.7.2, text after (2.106)
  printed: \text{an affine transform is also called an orthographic projection}
  corrected: \text{an orthographic projection is singular } (\det A = 0)\text{, so it is not an affine
    transform}
  kind: flawed argument
  source: notes
  note: An invertible idempotent block is the identity.
- item: (2.107)
  chapter: transforms
  marker: '# notes: (2.107) -- A singular, T_P invertible'
  where: §2.7.3, text after (2.107)
  printed: A \text{ must be invertible}
  corrected: T_P \text{ must be invertible};\ \det T_P = v\det A - a^T\operatorname{adj}(A)\,t
  kind: flawed argument
  source: notes
  note: An invertible A is neither necessary nor sufficient.
- item: (2.107)
  chapter: transforms
  marker: '# notes: (2.107) -- a = 0 gives an affine map'
  where: §2.7.3, text after (2.107)
  printed: a^T \text{ is a scaling}
  corrected: 'a^T \text{ is the perspective part: } x'' = \frac{A x + t}{a^T x + v}'
  kind: flawed argument
  source: notes
  note: Scalings live in A; with a = 0 the map is affine.
- item: table 2.3
  chapter: transforms
  marker: '# notes: table 2.3 -- misplaced and missing invariants'
  where: table 2.3, invariants
  printed: '\text{Euclidean: length, angle, volume; similarity: ratio of volumes; affine: parallelism,
    ratio of volumes}'
  corrected: '\text{Euclidean: length, area, volume; similarity: angle, ratio of lengths; affine: parallelism,
    ratio of volumes; projective: + cross ratio}'
  kind: omission
  source: notes
  note: 'Incomplete rather than wrong: read by inclusion (a class keeps the invariants of the wider classes),
    invariants are listed at the wrong class, and the cross ratio of projective maps is missing.'
- item: lemma 3.1
  chapter: proofs
  marker: '# notes: lemma 3.1'
  where: statement, proof line 3 and remark
  printed: q^2 = [\cos 2\Phi,\ \sin 2\Phi\,\mathbf{a}]
  corrected: q^2 = [\cos 2\Phi,\ \sin 2\Phi\,\mathbf{e}]
  kind: typo
  source: notes
  note: a for the axis e, three times; error of the notes.
- item: lemma 3.2
  chapter: proofs
  marker: '# notes: lemma 3.2'
  where: proof, third line of the right-hand side
  printed: \mathbf{0} + \alpha + \alpha\,\mathbf{a}_\parallel + \mathbf{a}_\parallel\times\beta\,\mathbf{e}
  corrected: \mathbf{0} + \alpha\,\mathbf{a}_\parallel + \mathbf{a}_\parallel\times\beta\,\mathbf{e}
  kind: typo
  source: cannot tell
  note: 'A stray term that the next line drops; a duplicated token, which the extraction also produces
    ((2.81) is printed twice): cannot tell.'
- item: lemma 3.3
  chapter: proofs
  marker: '# notes: lemma 3.3'
  where: statement
  printed: q\,a_\parallel = a_\parallel\,q^*
  corrected: q\,a_\perp = a_\perp\,q^*
  kind: wrong index
  source: notes
  note: With a_par the identity fails (scalar part -2 beta lambda).
- item: lemma 3.3
  chapter: proofs
  marker: '# notes: lemma 3.3'
  where: proof, left-hand side
  printed: \text{LHS} = e\,a_\perp
  corrected: \text{LHS} = q\,a_\perp
  kind: typo
  source: cannot tell
  note: 'A single glyph differs (e for q); an extraction misreading and a slip of the notes look alike
    here: cannot tell.'
- item: lemma 3.3
  chapter: proofs
  marker: '# notes: lemma 3.3'
  where: proof, reason for the zero scalar part
  printed: \beta\,\mathbf{e}\times\mathbf{a}_\perp = 0
  corrected: \beta\,\mathbf{e}\cdot\mathbf{a}_\perp = 0
  kind: typo
  source: cannot tell
  note: 'Cross product for dot product, one glyph: cannot tell.'
- item: lemma 3.3
  chapter: proofs
  marker: '# notes: lemma 3.3'
  where: proof, vector part
  printed: \mathbf{a}_\perp\times(-\beta\,\mathbf{e}) = (-\beta\,\mathbf{e})\times\mathbf{a}_\perp
  corrected: \mathbf{a}_\perp\times(-\beta\,\mathbf{e}) = \beta\,\mathbf{e}\times\mathbf{a}_\perp
  kind: sign
  source: cannot tell
  note: 'The next line silently undoes it. A sign: cannot tell.'
- item: (3.7)
  chapter: proofs
  marker: '# notes: (3.7)'
  where: §3.2, seventh line of the expansion of q a q^*
  printed: \ldots + \sin\tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\times\mathbf{a} - \sin^2\tfrac{\Phi}{2}(\mathbf{e}\times\mathbf{a})\times\mathbf{e}
  corrected: \ldots + 2\sin\tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\times\mathbf{a} - \sin^2\tfrac{\Phi}{2}(\mathbf{e}\times\mathbf{a})\times\mathbf{e}
  kind: omission
  source: notes
  note: The term -sc a x e dropped without being added; error of the notes.
- item: (3.7)
  chapter: proofs
  marker: '# notes: (3.7)'
  where: §3.2, tenth line, scalar part
  printed: -\sin\tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\cdot\mathbf{a} + \tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\cdot\mathbf{a}
  corrected: -\sin\tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\cdot\mathbf{a} + \sin\tfrac{\Phi}{2}\cos\tfrac{\Phi}{2}\,\mathbf{e}\cdot\mathbf{a}
  kind: extraction loss
  source: extraction
  note: The function name sin lost.
- item: (3.10)
  chapter: proofs
  marker: '# notes: (3.10)'
  where: §3.3, (3.10)
  printed: \mathbf{u}\,\mathbf{e}_b = R_{ba}\mathbf{u}\,\mathbf{e}_a
  corrected: \mathbf{u}^T\mathbf{e}_b = (R_{ba}\mathbf{u})^T\mathbf{e}_a
  kind: flawed argument
  source: notes
  note: u used as a diagonal array; the display of b has the wrong basis.
- item: (3.11)
  chapter: proofs
  marker: '# notes: (3.11)'
  where: §3.3, (3.11)
  printed: \mathbf{u}\,C_{ba} = R_{ba}\mathbf{u}
  corrected: \mathbf{u}^T C_{ba} = \mathbf{u}^T R_{ba}^T\ \ \forall\,\mathbf{u} \Rightarrow C_{ba} = R_{ba}^T
  kind: flawed argument
  source: notes
  note: False as printed for a general rotation.
- item: (3.15)
  chapter: proofs
  marker: '# notes: (3.15)'
  where: §3.4, first display of edot^x
  printed: \dot{\mathbf{e}}^\times = \begin{bmatrix} 0 & -\dot e_x & \dot e_y \\ \dot e_z & 0 & -\dot
    e_x \\ -\dot e_y & \dot e_x & 0 \end{bmatrix}
  corrected: \dot{\mathbf{e}}^\times = \begin{bmatrix} 0 & -\dot e_z & \dot e_y \\ \dot e_z & 0 & -\dot
    e_x \\ -\dot e_y & \dot e_x & 0 \end{bmatrix}
  kind: wrong index
  source: cannot tell
  note: One subscript; the matrix inside (3.15) is right. Cannot tell.
- item: (3.15)
  chapter: proofs
  marker: '# notes: (3.15)'
  where: (3.15), the factor e^x
  printed: \mathbf{e}^\times = \begin{bmatrix} 0 & e_z & e_y \\ e_z & 0 & -e_x \\ e_y & e_x & 0 \end{bmatrix}
  corrected: \mathbf{e}^\times = \begin{bmatrix} 0 & -e_z & e_y \\ e_z & 0 & -e_x \\ -e_y & e_x & 0 \end{bmatrix}
  kind: sign
  source: cannot tell
  note: Two minus signs lost; the product was computed with the right matrix. Cannot tell.
- item: (3.15)
  chapter: proofs
  marker: '# notes: (3.15)'
  where: (3.15)-(3.17), diagonal entries
  printed: -\dot e_x x
  corrected: -\dot e_x e_x
  kind: extraction loss
  source: extraction
  note: The letter e lost in several entries.
- item: (3.16)
  chapter: proofs
  marker: '# notes: (3.16)'
  where: §3.4, reason for (3.16)
  printed: \text{the derivative of a vector is orthogonal to it } (u = \omega\times u)
  corrected: \frac{d}{dt}\left(\mathbf{e}^T\mathbf{e}\right) = 2\,\dot{\mathbf{e}}^T\mathbf{e} = 0
  kind: flawed argument
  source: notes
  note: True only for vectors of constant length; a growing vector is a counterexample.
- item: (3.17)
  chapter: proofs
  marker: '# notes: (3.17)'
  where: (3.17), last form
  printed: = \dot{\mathbf{e}}\,\mathbf{e}^T
  corrected: = \mathbf{e}\,\dot{\mathbf{e}}^T
  kind: swapped symbols
  source: notes
  note: The heading of item 4 has the right order.
unchecked:
- item: definition 1.1
  chapter: slam_problem
  where: §1.1, first sentence
  printed: \text{即时定位于建图}
  corrected: \text{即时定位与建图}
  kind: typo
  source: notes
  note: An input-method homophone (yú for yǔ) in the Chinese name of SLAM; the book writes the corrected
    name without comment elsewhere.
- item: (2.1)
  chapter: vectors
  where: sentence after (2.1)
  printed: \boldsymbol{i}, \boldsymbol{j}, \boldsymbol{k} \text{ are the component vectors}
  corrected: u_x\boldsymbol{i}, u_y\boldsymbol{j}, u_z\boldsymbol{k} \text{ are the component vectors}
  kind: extraction loss
  source: extraction
  note: The coefficients may have been dropped by the extraction.
- item: definition 2.4
  chapter: axis_angle
  where: definition 2.4
  printed: S_a \text{ relative to } S_a
  corrected: S_b \text{ relative to } S_a
  kind: typo
  source: cannot tell
  note: 'One letter (a for b): a slip or a misreading, cannot tell.'
- item: definition 2.4
  chapter: axis_angle
  where: headings of §2.4.1 and the text after (2.37)
  printed: \text{方向余项矩阵}
  corrected: \text{方向余弦矩阵}
  kind: typo
  source: notes
  note: 'An input-method near-homophone (yúxiàng for yúxián), a slip of the notes: a text layer keeps
    the characters it was given.'
- item: (2.39)
  chapter: axis_angle
  where: text before (2.39)
  printed: \text{对焦线}
  corrected: \text{对角线}
  kind: typo
  source: notes
  note: An input-method homophone (duìjiāoxiàn for duìjiǎoxiàn, diagonal), a slip of the notes.
- item: (2.26)
  chapter: axis_angle
  where: text before (2.26)
  printed: \text{rotate } \mathbf{a} \text{ by } a \text{ to get } \mathbf{a}
  corrected: \text{rotate } \mathbf{a} \text{ by } \Phi \text{ to get } \mathbf{b}
  kind: extraction loss
  source: extraction
  note: Phi and b garbled.
- item: (2.65)
  chapter: quaternions
  where: (2.65)
  printed: '[s, -\nu]'
  corrected: '[s, -\mathbf{v}]'
  kind: extraction loss
  source: extraction
  note: v read as nu.
- item: (2.72)
  chapter: quaternion_rotation
  where: text before (2.72)
  printed: a = [0, \mathbf{a}_\perp]
  corrected: a_\perp = [0, \mathbf{a}_\perp]
  kind: typo
  source: cannot tell
  note: Name of the pure quaternion; a lost subscript or a slip, cannot tell.
- item: (2.79)
  chapter: quaternion_rotation
  where: prose after (2.79)
  printed: \text{坐标轴}
  corrected: \text{旋转轴}
  kind: typo
  source: notes
  note: 'Coordinate axis for rotation axis: another word, not a misread one; a slip of the notes.'
- item: (2.81)
  chapter: quaternion_rotation
  where: (2.81)
  printed: \text{(printed twice)}
  corrected: \text{(once)}
  kind: extraction loss
  source: extraction
  note: Duplicated by the extraction.
- item: (2.102)
  chapter: transforms
  where: §2.6.2, sentence before the composite
  printed: R_1, t_1 \text{ and } R_1, t_2
  corrected: R_1, t_1 \text{ and } R_2, t_2
  kind: wrong index
  source: cannot tell
  note: 'The equations that follow have R_2. One digit: cannot tell.'
- item: (3.7)
  chapter: proofs
  where: (3.7)
  printed: b = q\,a\,q^* = b = \ldots
  corrected: b = q\,a\,q^* = \ldots
  kind: typo
  source: cannot tell
  note: 'b written twice; harmless. A duplicated token, which the extraction also produces: cannot tell.'
- item: (3.10)
  chapter: proofs
  where: §3.3
  printed: \text{iff } b \text{, and a stray end-cases command}
  corrected: \text{(eliminate } b\text{)}
  kind: extraction loss
  source: extraction
  note: Arrow label and a stray LaTeX command.
- item: (3.14)
  chapter: proofs
  where: §3.4, heading of item 3
  printed: \mathbf{e}^\times\mathbf{e} = 0
  corrected: \dot{\mathbf{e}}^\times\mathbf{e} = -\mathbf{e}^\times\dot{\mathbf{e}}
  kind: typo
  source: cannot tell
  note: 'The heading reads as item 2''s. A heading copied by the notes, or dots and a right-hand side
    lost in the extraction: cannot tell.'
- item: (3.16)
  chapter: proofs
  where: §3.4, reason for (3.16)
  printed: u = \omega\times u
  corrected: \dot u = \omega\times u
  kind: extraction loss
  source: extraction
  note: The dot lost.
