# The paper's world exactly: the follower at its nominal parameters (delay 4 decisions, the PD
# gains and limits of Table 1), exact sensing, commands executed as given. Nothing is drawn.
name: nominal
