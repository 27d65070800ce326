//! Shared by the `fd_*` integration tests: finding Fast Downward or
//! skipping visibly (see `skip`), and small hand-written tasks.

#![allow(dead_code)]

pub use crate::skip::fast_downward;

/// One hand-made task with a known answer.
pub struct TinyTask {
    pub domain: &'static str,
    pub problem: &'static str,
}

/// Stack `a` on `b`: the optimal plan is `(pick a) (stack a b)`, cost 2.
pub const STACK: TinyTask = TinyTask {
    domain: "(define (domain stack)
  (:requirements :strips)
  (:predicates (clear ?x) (ontable ?x) (holding ?x) (on ?x ?y) (handempty))
  (:action pick :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (holding ?x) (not (clear ?x)) (not (ontable ?x)) (not (handempty))))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?y)))))",
    problem: "(define (problem stack-ab) (:domain stack)
  (:objects a b)
  (:init (clear a) (clear b) (ontable a) (ontable b) (handempty))
  (:goal (on a b)))",
};

/// One token, two uses that each consume it; both are required. Relaxed
/// reachability succeeds, so only a complete search proves it unsolvable.
pub const ONCE: TinyTask = TinyTask {
    domain: "(define (domain once)
  (:requirements :strips)
  (:predicates (have) (done1) (done2))
  (:action use1 :parameters () :precondition (have) :effect (and (not (have)) (done1)))
  (:action use2 :parameters () :precondition (have) :effect (and (not (have)) (done2))))",
    problem: "(define (problem once-1) (:domain once)
  (:init (have))
  (:goal (and (done1) (done2))))",
};

/// 24 independent switches that must all end up on, and a goal that needs a
/// token no action gives back: 2^24 reachable states, relaxed-solvable,
/// unsolvable (the switches are in the goal so that no translator can drop
/// them as irrelevant). Blind search
/// takes far longer than the limits the tests set.
pub const SWITCHES: TinyTask = TinyTask {
    domain: "(define (domain switches)
  (:requirements :strips :typing)
  (:types switch)
  (:predicates (on ?s - switch) (off ?s - switch) (have) (done1) (done2))
  (:action flip-on :parameters (?s - switch)
    :precondition (off ?s) :effect (and (on ?s) (not (off ?s))))
  (:action flip-off :parameters (?s - switch)
    :precondition (on ?s) :effect (and (off ?s) (not (on ?s))))
  (:action use1 :parameters () :precondition (have) :effect (and (not (have)) (done1)))
  (:action use2 :parameters () :precondition (have) :effect (and (not (have)) (done2))))",
    problem: "(define (problem switches-24) (:domain switches)
  (:objects s1 s2 s3 s4 s5 s6 s7 s8 s9 s10 s11 s12 s13 s14 s15 s16 s17 s18 s19 s20
            s21 s22 s23 s24 - switch)
  (:init (have) (off s1) (off s2) (off s3) (off s4) (off s5) (off s6) (off s7) (off s8)
         (off s9) (off s10) (off s11) (off s12) (off s13) (off s14) (off s15) (off s16)
         (off s17) (off s18) (off s19) (off s20) (off s21) (off s22) (off s23) (off s24))
  (:goal (and (done1) (done2) (on s1) (on s2) (on s3) (on s4) (on s5) (on s6) (on s7)
              (on s8) (on s9) (on s10) (on s11) (on s12) (on s13) (on s14) (on s15) (on s16)
              (on s17) (on s18) (on s19) (on s20) (on s21) (on s22) (on s23) (on s24))))",
};
