; Modélisation du problème
(define (problem trois-villes) (:domain roads)
  (:objects a b c départ)
  (:init (at a) (road a b) (road b c))
  (:goal (at c)))
