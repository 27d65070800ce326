; The assignment's complete problem example (section 6.4), copied verbatim
; except for this comment.
(define (problem blocks-manipulation-test1)
  (:domain blocks-world)

  (:objects
    arm1 - arm
    block_a block_b block_c block_d block_e - block
    table1 table2 table3 - location
  )

  (:init
    ; Arm states
    (arm-empty arm1)

    ; Initial block configuration
    ; Stack 1 on table1: block_a on block_b
    (on block_a block_b)
    (on-table block_b)
    (at block_b table1)
    (clear block_a)

    ; block_c alone on table1
    (on-table block_c)
    (at block_c table1)
    (clear block_c)

    ; Stack 2 on table2: block_d on block_e
    (on block_d block_e)
    (on-table block_e)
    (at block_e table2)
    (clear block_d)
  )

  (:goal
    (and
      ; Build a tower on table3
      ; block_a on block_b on block_c on block_d on block_e
      (on block_a block_b)
      (on block_b block_c)
      (on block_c block_d)
      (on block_d block_e)
      (on-table block_e)
      (at block_e table3)
    )
  )
)
