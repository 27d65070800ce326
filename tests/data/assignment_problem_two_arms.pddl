; The assignment's complete problem example (section 6.4) with a second arm.
(define (problem blocks-manipulation-test1)
  (:domain blocks-world)

  (:objects
    arm1 arm2 - arm
    block_a block_b block_c block_d block_e - block
    table1 table2 table3 - location
  )

  (:init
    (arm-empty arm1)
    (arm-empty arm2)

    (on block_a block_b)
    (on-table block_b)
    (at block_b table1)
    (clear block_a)

    (on-table block_c)
    (at block_c table1)
    (clear block_c)

    (on block_d block_e)
    (on-table block_e)
    (at block_e table2)
    (clear block_d)
  )

  (:goal
    (and
      (on block_a block_b)
      (on block_b block_c)
      (on block_c block_d)
      (on block_d block_e)
      (on-table block_e)
      (at block_e table3)
    )
  )
)
