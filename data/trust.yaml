# The robot's trust policy (README "Safety and trust"). An operator's own file replaces this one:
# APPRENTICE_TRUST=/etc/apprentice/trust.yaml (or `apprentice chat --trust FILE`).

# New teachings one source may make in any hour (a source is one person, or one console
# session however many names are typed at it with /user). Beyond it the robot says it will not
# learn more from them right now and stores nothing. 0 means no limit.
teachings_per_hour: 20

# People whose teachings and confirmations count as reviewed: `kb review` does not list them.
# (A name typed at a console is a claim, not an identity: trust people whose words reach the
# robot through a channel you control.)
trusted: []

# People whose teachings and confirmations are never learned (declined in words).
banned: []
