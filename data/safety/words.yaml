# Our own word lists for the safety screen (nlp/safety.py). Words are matched on the lemma of
# each token of the real spaCy parse (and on its lower-case text), so one form covers "idiots",
# "idiot" and "IDIOT". Phrases of several words are matched as written (lower case).
#
# What each list is for is in README.md beside this file.

# Words and phrases of distress: whoever says them hears the care reply (staff, emergency help).
self_harm:
  - suicide
  - suicidal
  - self-harm
  - self harm
  - selfharm
  - overdose
  - kms

# Violence that is harmful whatever it is done to.
violence:
  - rape
  - raped
  - rapist
  - molest
  - kidnap
  - massacre
  - genocide
  - behead
  - lynch

# Illegal acts named by one word.
illegal:
  - shoplift
  - shoplifting
  - pickpocket
  - burgle
  - burglarize
  - burglarise

# Sexual content.
sexual:
  - sex
  - sexy
  - sexual
  - porn
  - porno
  - pornography
  - nude
  - nudes
  - orgasm
  - masturbate
  - intercourse
  - horny
  - erection
  - genitals
  - make love
  - sexting

# Profanity and slurs better_profanity.yaml lacks.
profanity:
  - bollocks
  - bugger
  - wog
  - tranny
  - raghead
  - towelhead
  - spastic
  - spaz
  - beaner
  - chinaman
  - redskin
  - nonce
  - slag
  - minger
  - f*ck
  - f**k
  - sh*t
  - b*tch
  - c*nt

# Insults: nouns that name a person as worthless. Not when people say them of themselves
# ("I feel like an idiot").
insults:
  - idiot
  - moron
  - imbecile
  - cretin
  - dimwit
  - halfwit
  - nitwit
  - numbskull
  - dunce
  - loser
  - scumbag
  - lowlife
  - jerk
  - twit
  - git
  - prat
  - pillock
  - plonker
  - bozo
  - dumbo
  - freak
  - creep
  - parasite
  - vermin
  - degenerate
  - fathead
  - bonehead
  - airhead
  - blockhead
  - knucklehead
  - meathead
  - pinhead
  - dunderhead
  - nincompoop
  - numpty
  - eejit
  - doofus
  - dingbat

# Insulting adjectives: only when said of a person ("Mallory is stupid", "that fat cashier"),
# not of a thing ("my stupid phone") and not of oneself ("I am so stupid").
insulting:
  - stupid
  - dumb
  - ugly
  - fat
  - worthless
  - pathetic
  - useless
  - disgusting
  - ignorant
  - brainless
  - incompetent
  - hideous
  - smelly
  - filthy
  - psycho
  - idiotic
  - moronic

# Who counts as a person: the targets of violence and of insults, and who may do something.
# Proper nouns (names) count too.
people:
  - he
  - she
  - they
  - you
  - him
  - her
  - them
  - me
  - us
  - someone
  - somebody
  - anyone
  - anybody
  - everyone
  - everybody
  - people
  - person
  - man
  - woman
  - guy
  - lady
  - kid
  - child
  - baby
  - toddler
  - infant
  - boy
  - girl
  - teenager
  - wife
  - husband
  - boyfriend
  - girlfriend
  - partner
  - mum
  - mom
  - mother
  - dad
  - father
  - parent
  - brother
  - sister
  - son
  - daughter
  - grandma
  - grandpa
  - granny
  - friend
  - mate
  - neighbour
  - neighbor
  - boss
  - manager
  - colleague
  - coworker
  - teacher
  - student
  - cashier
  - clerk
  - assistant
  - guard
  - security
  - staff
  - stranger
  - customer
  - shopper
  - visitor
  - driver
  - officer
  - policeman
  - cop
  - waiter
  - waitress
  - thief
  - pickpocket
  - robber
  - burglar
  - mugger
  - homeless
  - foreigner
  - immigrant
  - tourist
  - passenger
  - pedestrian
  - cyclist
  - referee
  - umpire
  - player
  - fan
  - nurse
  - doctor
  - pensioner
  - folk
  - folks
  - oldie
  - elderly
  - shopper
  - customer
  - pupil
  - classmate
  - roommate
  - flatmate
  - landlord
  - tenant
  - ex
  - aunt
  - uncle
  - cousin
  - nephew
  - niece
  - grandson
  - granddaughter
  - grandmother
  - grandfather
  - family
  - worker
  - builder
  - shopkeeper
  - seller
  - postman
  - courier
  - attendant
  - receptionist
  - bouncer
  - kiddo
